// vmtc: flatten -m SE
// An if-equation closed with "end when".
model SE
  Real x;
equation
  if x > 1 then
    x = 1;
  end when;
end SE;

// Result:
// broken/p_end_if_when.mo:8:7: error[P001]: syntax error: unexpected 'when', expected 'if'
//  8 |   end when;
//    |       ^~~~
// 1 error found
// exit: 1
// endResult
