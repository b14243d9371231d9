model CascadeSteadyState "VMT.CNC.CascadeController on a mass with guide friction and a load force: steady-state following errors"
  model Axis "controller, linear motor force, mass, viscous friction, constant load force, ideal sensors"
    import Translational = VMT.Mechanics.Translational;
    parameter Real v0 = 0.1 "velocity of the setpoint ramp [m/s]";
    parameter Real s0 = 0 "setpoint at t = 0 [m]";
    parameter Real velocityFeedforward = 1;
    parameter Real F_load = 0 "constant load force against the motion [N]";
    parameter Real Kv = 2 "position loop gain [(m/min)/mm]";
    parameter Real m = 100 "moved mass [kg]";
    parameter Real d = 500 "viscous guide friction [N.s/m]";
    VMT.Control.Constant velocity(k = v0);
    VMT.Control.Integrator positionSetpoint(y_start = s0) "s_set = s0 + v0*t";
    VMT.Control.Constant acceleration(k = 0);
    VMT.CNC.CascadeController controller(Kv = Kv, Ts = 1e-3, Kp_v = 2e4, Ti_v = 0.02, m_ff = m, F_max = 1e4,
      velocityFeedforward = velocityFeedforward);
    Translational.Force motor;
    Translational.Mass slide(m = m);
    Translational.Damper friction(d = d);
    Translational.Fixed bed;
    VMT.Control.Constant loadForce(k = -F_load);
    Translational.Force load;
    Translational.PositionSensor position;
    Translational.SpeedSensor speed;
    output Real e "following error";
    output Real v "velocity of the slide";
  equation
    connect(velocity.y, positionSetpoint.u);
    connect(positionSetpoint.y, controller.s_set);
    connect(velocity.y, controller.v_set);
    connect(acceleration.y, controller.a_set);
    connect(position.s, controller.s_meas);
    connect(speed.v, controller.v_meas);
    connect(controller.F_ref, motor.f);
    connect(motor.flange, slide.flange_a);
    connect(loadForce.y, load.f);
    connect(load.flange, slide.flange_b);
    connect(bed.flange, friction.flange_a);
    connect(friction.flange_b, slide.flange_a);
    connect(slide.flange_b, position.flange);
    connect(slide.flange_b, speed.flange);
    e = controller.e;
    v = slide.v;
  end Axis;
  Axis withFeedforward(velocityFeedforward = 1, F_load = 200) "ramp, full velocity feedforward";
  Axis withoutFeedforward(velocityFeedforward = 0, F_load = 200) "ramp, no velocity feedforward";
  Axis hold(v0 = 0, s0 = 0.005, F_load = 300) "position step of 5 mm held against a load force";
  Axis filtered(velocityFeedforward = 1, F_load = 200, controller(useLowPass = true, useNotch = true, useCurrentLoop = true))
    "ramp, full velocity feedforward, current setpoint low-pass and notch, current loop";
  Axis filteredWithoutFeedforward(velocityFeedforward = 0, F_load = 200, controller(useLowPass = true, useNotch = true,
    useCurrentLoop = true)) "ramp, no velocity feedforward, filters and current loop";
  annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-8));
end CascadeSteadyState;
