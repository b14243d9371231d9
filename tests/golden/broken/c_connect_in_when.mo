// vmtc: flatten -m ConnectInWhen
// connect() inside a when-equation (MLS 8.3.5).
connector Pin
  Real v;
  flow Real i;
end Pin;

model A
  Pin p;
end A;

model ConnectInWhen
  A a;
  A b;
equation
  when time > 1 then
    connect(a.p, b.p);
  end when;
end ConnectInWhen;

// Result:
// broken/c_connect_in_when.mo:17:5: error[F011]: connect() is not allowed inside a when-equation
//  17 |     connect(a.p, b.p);
//     |     ^~~~~~~~~~~~~~~~~
// help: move it out of the when-equation (MLS 8.3.5)
// 1 error found
// exit: 1
// endResult
