// vmtc: flatten -m ConnectInIf
// connect() inside an if-equation whose condition is not a parameter expression (MLS 9.3:
// connect() is not used in if-equations with non-parameter conditions).
connector Pin
  Real v;
  flow Real i;
end Pin;
model P1
  Pin p;
end P1;
model ConnectInIf
  P1 a;
  P1 b;
equation
  if time > 1 then
    connect(a.p, b.p);
  end if;
end ConnectInIf;

// Result:
// broken/f_connect_in_if_time.mo:16:5: error[F012]: connect() inside an if-equation whose condition is not a parameter expression
//  16 |     connect(a.p, b.p);
//     |     ^~~~~~~~~~~~~~~~~
// help: connections are fixed before simulation: make the condition a parameter expression (MLS 8.3.4)
// 1 error found
// exit: 1
// endResult
