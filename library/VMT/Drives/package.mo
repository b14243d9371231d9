within VMT;
package Drives "Feed drive components: motors and transmissions"
  annotation(Documentation(info = "<html>
<p>Motors with an ideal current loop (the commanded current flows at once; its force or torque is
limited) and transmissions built from the ideal elements of <code>VMT.Mechanics</code>: gearbox,
rack and pinion, ball screw. Housings and stators that are not modelled as flanges are fixed in the
inertial frame.</p>
</html>"));
end Drives;
