// vmtc: --dump=index -m SpeedGear
// The differentiated constraint must be d/dt(w1 - ratio*w2) = der(w1) - ratio*der(w2).
model SpeedGear
  parameter Real J1 = 1, J2 = 2, ratio = 3;
  Real w1, w2, tau;
equation
  J1 * der(w1) = 1 - tau;
  J2 * der(w2) = ratio * tau;
  w1 = ratio * w2;
end SpeedGear;

// Result:
// index reduction of SpeedGear: 1 equations differentiated
//   d/dt line 9: 0 = der(w1) - (ratio * der(w2))
//   state w2
//   dummy derivative der(w1)
// exit: 0
// endResult
