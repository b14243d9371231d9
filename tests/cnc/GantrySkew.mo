// A gantry's two sides (masses m, guide friction d) joined by the cross beam's yaw stiffness k,
// each with its own linear motor and ruler, held at s = 0 by VMT.CNC.GantryController; from
// t = 0.05 s a constant force F_d pushes the slave side only.
model GantrySkew
  import Translational = VMT.Mechanics.Translational;
  parameter Real m = 500 "mass of each side [kg]";
  parameter Real d = 2000 "viscous guide friction of each side [N.s/m]";
  parameter Real k = 5e6 "yaw stiffness of the cross beam between the sides [N/m]";
  parameter Real F_d = 1000 "disturbance on the slave side [N]";
  parameter Real Ti_v = 0.02 "velocity loop integral time [s] (1e9: proportional only)";
  VMT.CNC.GantryController gantry(Kv = 2, Kp_v = 5e4, Ti_v = Ti_v, K_sync = 30, m_ff = m, F_max = 1e5);
  VMT.Control.Constant zero(k = 0);
  Translational.Mass masterSide(m = m);
  Translational.Mass slaveSide(m = m);
  Translational.Damper masterGuide(d = d);
  Translational.Damper slaveGuide(d = d);
  Translational.Spring crossBeam(c = k);
  Translational.Fixed bed;
  Translational.Force masterMotor;
  Translational.Force slaveMotor;
  Translational.Force disturbance;
  VMT.Control.Step disturbanceForce(height = F_d, startTime = 0.05);
  output Real x1 = masterSide.s;
  output Real x2 = slaveSide.s;
  output Real skew = gantry.skew;
equation
  connect(zero.y, gantry.s_set);
  connect(zero.y, gantry.v_set);
  connect(zero.y, gantry.a_set);
  gantry.s_master = masterSide.s;
  gantry.v_master = masterSide.v;
  gantry.s_slave = slaveSide.s;
  gantry.v_slave = slaveSide.v;
  connect(gantry.F_master, masterMotor.f);
  connect(gantry.F_slave, slaveMotor.f);
  connect(disturbanceForce.y, disturbance.f);
  connect(masterMotor.flange, masterSide.flange_a);
  connect(slaveMotor.flange, slaveSide.flange_a);
  connect(disturbance.flange, slaveSide.flange_a);
  connect(bed.flange, masterGuide.flange_a);
  connect(masterGuide.flange_b, masterSide.flange_a);
  connect(bed.flange, slaveGuide.flange_a);
  connect(slaveGuide.flange_b, slaveSide.flange_a);
  connect(masterSide.flange_b, crossBeam.flange_a);
  connect(crossBeam.flange_b, slaveSide.flange_b);
end GantrySkew;
