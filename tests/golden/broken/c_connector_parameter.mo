// vmtc: flatten -m ConnectorParameter
// A connector component declared parameter (MLS 9.3: a connector component shall not be declared
// parameter or constant).
connector Pin
  Real v;
  flow Real i;
end Pin;
model ConnectorParameter
  parameter Pin p;
end ConnectorParameter;

// Result:
// broken/c_connector_parameter.mo:9:17: error[C008]: connector 'p' cannot be declared 'parameter'
//  9 |   parameter Pin p;
//    |                 ^
// help: connectors carry variables that change during simulation (MLS 9.3)
// 1 error found
// exit: 1
// endResult
