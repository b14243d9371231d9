// vmtc: flatten -m CT
// Matched connector elements need the same primitive type (MLS 9.3): Real vs Integer.
connector CA
  Real v;
  flow Real i;
end CA;
connector CB
  Integer v;
  flow Real i;
end CB;
model MA
  CA c;
end MA;
model MB
  CB c;
end MB;
model CT
  MA a;
  MB b;
equation
  connect(a.c, b.c);
end CT;

// Result:
// broken/c_element_types.mo:21:3: error[C006]: 'a.c.v' is Real but 'b.c.v' is Integer
//  21 |   connect(a.c, b.c);
//     |   ^~~~~~~~~~~~~~~~~
// help: connected connector elements need the same type (MLS 9.3)
// 1 error found
// exit: 1
// endResult
