within VMT;
package Units "SI types of the physical quantities used in VMT (names and units as in Modelica.Units.SI)"
  type Time = Real(final quantity = "Time", final unit = "s") "time";
  type Frequency = Real(final quantity = "Frequency", final unit = "Hz") "frequency";
  type AngularFrequency = Real(final quantity = "AngularFrequency", final unit = "rad/s") "angular frequency";
  type Length = Real(final quantity = "Length", final unit = "m") "length";
  type Position = Real(final quantity = "Length", final unit = "m") "absolute position";
  type Distance = Real(final quantity = "Length", final unit = "m", min = 0) "distance (not negative)";
  type Velocity = Real(final quantity = "Velocity", final unit = "m/s") "velocity";
  type Acceleration = Real(final quantity = "Acceleration", final unit = "m/s2") "acceleration";
  type Jerk = Real(final quantity = "Jerk", final unit = "m/s3") "jerk";
  type Mass = Real(final quantity = "Mass", final unit = "kg", min = 0) "mass";
  type Force = Real(final quantity = "Force", final unit = "N") "force";
  type TranslationalSpringConstant = Real(final quantity = "TranslationalSpringConstant", final unit = "N/m") "translational stiffness";
  type TranslationalDampingConstant = Real(final quantity = "TranslationalDampingConstant", final unit = "N.s/m") "translational (viscous) damping coefficient";
  type Angle = Real(final quantity = "Angle", final unit = "rad", displayUnit = "deg") "angle";
  type AngularVelocity = Real(final quantity = "AngularVelocity", final unit = "rad/s") "angular velocity";
  type AngularAcceleration = Real(final quantity = "AngularAcceleration", final unit = "rad/s2") "angular acceleration";
  type Torque = Real(final quantity = "Torque", final unit = "N.m") "torque";
  type MomentOfInertia = Real(final quantity = "MomentOfInertia", final unit = "kg.m2", min = 0) "moment of inertia";
  type RotationalSpringConstant = Real(final quantity = "RotationalSpringConstant", final unit = "N.m/rad") "torsional stiffness";
  type RotationalDampingConstant = Real(final quantity = "RotationalDampingConstant", final unit = "N.m.s/rad") "torsional (viscous) damping coefficient";
  type Current = Real(final quantity = "ElectricCurrent", final unit = "A") "electric current";
  type ForceConstant = Real(final quantity = "ForceConstant", final unit = "N/A") "force constant of a linear motor";
  type TorqueConstant = Real(final quantity = "TorqueConstant", final unit = "N.m/A") "torque constant of a rotary motor";
  type TranslationPerAngle = Real(final quantity = "TranslationPerAngle", final unit = "m/rad") "translation per angle (e.g. pitch radius of a pinion)";
  type AnglePerTranslation = Real(final quantity = "AnglePerTranslation", final unit = "rad/m") "angle per translation (ratio of a rotation to translation gear)";
  type PositionLoopGainCNC = Real(final quantity = "PositionLoopGain", final unit = "m/(min.mm)") "position loop gain Kv as CNC manuals quote it: speed in m/min per mm of following error (1 (m/min)/mm = 16.667 1/s)";
  type PositionLoopGain = Real(final quantity = "PositionLoopGain", final unit = "1/s") "position loop gain Kv in SI units";
  type DampingRatio = Real(final quantity = "DampingRatio", final unit = "1", min = 0) "damping ratio (Lehr's damping) of a second-order element";
  annotation(Documentation(info = "<html>
<p>Every physical variable and parameter of VMT is declared with one of these types, so that its
quantity and unit are attached to the declaration. Names and units are those of
<code>Modelica.Units.SI</code>; <code>PositionLoopGainCNC</code> is the non-SI unit in which CNC
manuals quote the position loop gain.</p>
</html>"));
end Units;
