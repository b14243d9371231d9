within VMT.CNC;
block GantryController "Dual-drive (gantry) axis: master and slave cascade controllers on their own rulers, with the slave synchronized to the master"
  parameter Units.PositionLoopGainCNC Kv = 1 "position loop gain of both sides, (m/min)/mm";
  parameter Units.Time Ts(min = 0) = 1e-3 "sample period of the position loops";
  parameter Real velocityFeedforward = 1 "weight of the velocity feedforward";
  parameter Real accelerationFeedforward = 1 "weight of the acceleration feedforward";
  parameter Units.Mass m_ff(min = 0) = 100 "moving mass per side assumed by the acceleration feedforward";
  parameter Units.TranslationalDampingConstant Kp_v(min = 0) = 1e4 "velocity loop gain of each side";
  parameter Units.Time Ti_v(min = 0) = 0.01 "velocity loop integral time";
  parameter Units.Force F_max(min = 0) = 5000 "force limit of each side";
  parameter Real K_sync(unit = "1/s", min = 0) = 10 "synchronization gain: slave speed correction per metre of skew (master minus slave position)";
  Control.RealInput s_set(unit = "m") "position setpoint of the axis";
  Control.RealInput v_set(unit = "m/s") "velocity setpoint (feedforward)";
  Control.RealInput a_set(unit = "m/s2") "acceleration setpoint (feedforward)";
  Control.RealInput s_master(unit = "m") "ruler of the master side";
  Control.RealInput v_master(unit = "m/s") "motor speed of the master side";
  Control.RealInput s_slave(unit = "m") "ruler of the slave side";
  Control.RealInput v_slave(unit = "m/s") "motor speed of the slave side";
  Control.RealOutput F_master(unit = "N") "force command of the master motor";
  Control.RealOutput F_slave(unit = "N") "force command of the slave motor";
  Control.RealOutput e(unit = "m") "following error of the master side";
  Control.RealOutput skew(unit = "m") "position difference master minus slave (gantry yaw times the rulers' spacing)";
  CascadeController master(final Kv = Kv, final Ts = Ts, final velocityFeedforward = velocityFeedforward,
    final accelerationFeedforward = accelerationFeedforward, final m_ff = m_ff, final Kp_v = Kp_v, final Ti_v = Ti_v,
    final F_max = F_max);
  CascadeController slave(final Kv = Kv, final Ts = Ts, final velocityFeedforward = velocityFeedforward,
    final accelerationFeedforward = accelerationFeedforward, final m_ff = m_ff, final Kp_v = Kp_v, final Ti_v = Ti_v,
    final F_max = F_max, final useVelocityCorrection = true);
  Control.Feedback positionDifference "master minus slave ruler";
  Control.Gain synchronization(final k = K_sync) "slave speed correction";
equation
  connect(s_set, master.s_set);
  connect(v_set, master.v_set);
  connect(a_set, master.a_set);
  connect(s_set, slave.s_set);
  connect(v_set, slave.v_set);
  connect(a_set, slave.a_set);
  connect(s_master, master.s_meas);
  connect(v_master, master.v_meas);
  connect(s_slave, slave.s_meas);
  connect(v_slave, slave.v_meas);
  connect(s_master, positionDifference.u1);
  connect(s_slave, positionDifference.u2);
  connect(positionDifference.y, synchronization.u);
  connect(synchronization.y, slave.v_correction);
  connect(positionDifference.y, skew);
  connect(master.F_ref, F_master);
  connect(slave.F_ref, F_slave);
  connect(master.e, e);
  annotation(Documentation(info = "<html>
<p>Two motors on one axis, each measured by its own ruler (a gantry's two sides): both sides
follow the same setpoint with their own cascade (<code>CascadeController</code>); the slave's speed
command gets <code>K_sync*(s_master - s_slave)</code> on top (position difference compensation,
cross-coupling), so a disturbance that yaws the gantry is corrected by the slave moving towards
the master, not only towards the setpoint. <code>K_sync = 0</code> leaves two independent axes.</p>
</html>"));
end GantryController;
