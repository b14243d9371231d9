within VMT.Mechanics.Frames;
model Accelerometer "A massless accelerometer at a frame: the translational acceleration in the body's axes"
  Frame frame;
  Control.RealOutput a[3](each unit = "m/s2") "acceleration of the frame's point";
  Units.Velocity v[3] "velocity of the frame's point";
equation
  v = der(frame.u);
  a = der(v);
  frame.f = zeros(3);
  frame.t = zeros(3);
end Accelerometer;
