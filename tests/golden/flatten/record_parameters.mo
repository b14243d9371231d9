// vmtc: flatten -m RecordParameters
// A record as a parameter set: a record constructor as declaration equation sets the fields
// (positional and named, missing fields keep their defaults), and one record can copy another.
record MotorData
  parameter Real R = 1 "resistance";
  parameter Real L = 0.1;
  parameter Real k = 0.5;
end MotorData;

model Motor
  parameter MotorData d;
  Real i(start = 0);
equation
  d.L * der(i) = 10 - d.R * i;
end Motor;

model RecordParameters
  parameter MotorData big = MotorData(2, k = 0.8);
  Motor m(d = big);
  Motor n(d = MotorData(R = 5, L = 0.2));
end RecordParameters;

// Result:
// class RecordParameters
//   parameter Real big.R = 2 "resistance";
//   parameter Real big.L = 0.1;
//   parameter Real big.k = 0.8;
//   parameter Real m.d.R = big.R "resistance";
//   parameter Real m.d.L = big.L;
//   parameter Real m.d.k = big.k;
//   Real m.i(start = 0);
//   parameter Real n.d.R = 5 "resistance";
//   parameter Real n.d.L = 0.2;
//   parameter Real n.d.k = 0.5;
//   Real n.i(start = 0);
// equation
//   m.d.L * der(m.i) = 10 - m.d.R * m.i;
//   n.d.L * der(n.i) = 10 - n.d.R * n.i;
// end RecordParameters;
// exit: 0
// endResult
