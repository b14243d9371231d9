// vmtc: flatten -m Unbalanced
// A connector with two potential variables and one flow variable (MLS 9.3.1: a non-partial
// connector has as many flow variables as variables that are neither parameter, constant, input,
// output nor flow).
connector Port
  Real v;
  Real w;
  flow Real i;
end Port;
connector Signal = Real;
model Unbalanced
  Port p;
  Signal s;
equation
  p.v = 1;
  p.w = 2;
  s = 3;
end Unbalanced;

// Result:
// broken/i_connector_unbalanced.mo:12:3: error[I014]: connector 'Port' has 2 potential variables but 1 flow variable
//  12 |   Port p;
//     |   ^~~~
// help: a connector needs one flow variable per variable that is neither input, output, parameter, constant nor flow; declare signals input or output (MLS 9.3.1)
// broken/i_connector_unbalanced.mo:13:3: error[I014]: connector 'Signal' has 1 potential variable but 0 flow variables
//  13 |   Signal s;
//     |   ^~~~~~
// help: a connector needs one flow variable per variable that is neither input, output, parameter, constant nor flow; declare signals input or output (MLS 9.3.1)
// 2 errors found
// exit: 1
// endResult
