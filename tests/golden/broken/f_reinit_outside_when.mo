// vmtc: flatten -m ReinitOutsideWhen
// reinit() in an ordinary equation section (MLS 8.3.6: only in the body of a when-equation).
model ReinitOutsideWhen
  Real v(start = 1, fixed = true);
equation
  der(v) = -1;
  reinit(v, 0);
end ReinitOutsideWhen;

// Result:
// broken/f_reinit_outside_when.mo:7:3: error[F015]: reinit() is allowed only inside a when-equation
//  7 |   reinit(v, 0);
//    |   ^~~~~~~~~~~~
// help: put it in the when-equation of the event that resets the state (MLS 8.3.6)
// 1 error found
// exit: 1
// endResult
