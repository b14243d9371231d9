model DiscretePI "VMT.Control.Discrete.PI closing a loop around a PT1 plant, and a ZeroOrderHold of a ramp"
  parameter Real r = 1 "reference (constant)";
  parameter Real Ts = 0.05 "sample period [s]";
  parameter Real kp = 1.2 "proportional gain of the PI";
  parameter Real Ti = 0.3 "integral time of the PI [s]";
  parameter Real Tp = 0.4 "time constant of the plant [s]";
  parameter Real kplant = 2 "gain of the plant";
  VMT.Control.Constant reference(k = r);
  VMT.Control.Feedback error;
  VMT.Control.Discrete.PI controller(k = kp, Ti = Ti, Ts = Ts, startTime = 0);
  VMT.Control.PT1 plant(k = kplant, T = Tp);
  VMT.Control.Constant slope(k = 1);
  VMT.Control.Integrator ramp "ramp t";
  VMT.Control.Discrete.ZeroOrderHold hold(Ts = Ts, startTime = 0.01);
  output Real x "plant output";
  output Real u "controller output (held)";
  output Real z "held ramp";
equation
  connect(reference.y, error.u1);
  connect(plant.y, error.u2);
  connect(error.y, controller.u);
  connect(controller.y, plant.u);
  connect(slope.y, ramp.u);
  connect(ramp.y, hold.u);
  x = plant.y;
  u = controller.y;
  z = hold.y;
  annotation(experiment(StartTime = 0, StopTime = 1, Interval = 0.0125, Tolerance = 1e-9));
end DiscretePI;
