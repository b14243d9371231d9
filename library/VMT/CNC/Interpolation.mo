within VMT.CNC;
package Interpolation "The CNC interpolator of libvmtcnc: a G-code program planned for the axis limits, as an external object and its functions"
  class Program "An NC program read, planned (look-ahead, jerk-limited) and interpolated for a machine's axis limits"
    extends ExternalObject;
    function constructor "Reads and plans the program; every error of the program ends the run before the simulation starts (SI units)"
      input String file "G-code file (RS-274 milling subset), relative to the working directory of the run";
      input Real originX "machine position of the program's zero, m (X, Y, Z) and rad (A, B, C)";
      input Real originY;
      input Real originZ;
      input Real originA;
      input Real originB;
      input Real originC;
      input Real velocityX "axis velocity limits, m/s and rad/s";
      input Real velocityY;
      input Real velocityZ;
      input Real velocityA;
      input Real velocityB;
      input Real velocityC;
      input Real accelerationX "axis acceleration limits, m/s2 and rad/s2";
      input Real accelerationY;
      input Real accelerationZ;
      input Real accelerationA;
      input Real accelerationB;
      input Real accelerationC;
      input Real jerkX "axis jerk limits, m/s3 and rad/s3";
      input Real jerkY;
      input Real jerkZ;
      input Real jerkA;
      input Real jerkB;
      input Real jerkC;
      input Real contourTolerance "largest rounding of corners and arcs, m";
      input Real feedOverride "factor on the programmed feeds";
      input Real toolChangeTime "s";
      output Program program;
    external "C" program = vmt_cnc_program_create(file, originX, originY, originZ, originA, originB, originC, velocityX,
      velocityY, velocityZ, velocityA, velocityB, velocityC, accelerationX, accelerationY, accelerationZ, accelerationA,
      accelerationB, accelerationC, jerkX, jerkY, jerkZ, jerkA, jerkB, jerkC, contourTolerance, feedOverride, toolChangeTime)
      annotation(Library = {"vmtcnc", "vmtmachining"});
    end constructor;

    function destructor
      input Program program;
    external "C" vmt_cnc_program_destroy(program) annotation(Library = {"vmtcnc", "vmtmachining"});
    end destructor;
  end Program;

  function setpoint "Setpoint of axis 1..6 (X, Y, Z, A, B, C) at time t: position (order 0, m or rad), velocity (1), acceleration (2), jerk (3)"
    input Program program;
    input Integer axis;
    input Integer order;
    input Real t;
    output Real value;
  external "C" value = vmt_cnc_setpoint(program, axis, order, t) annotation(Library = {"vmtcnc", "vmtmachining"});
  end setpoint;

  function spindleSpeed "Spindle speed command at time t, rad/s (positive M3, negative M4, 0 M5)"
    input Program program;
    input Real t;
    output Real w;
  external "C" w = vmt_cnc_spindle_speed(program, t) annotation(Library = {"vmtcnc", "vmtmachining"});
  end spindleSpeed;

  function tool "Tool in the spindle at time t (the last T word with M6)"
    input Program program;
    input Real t;
    output Integer number;
  external "C" number = vmt_cnc_tool(program, t) annotation(Library = {"vmtcnc", "vmtmachining"});
  end tool;

  function contourError "Distance of a machine point from the programmed path, among the blocks run in the lookBack before t"
    input Program program;
    input Real x;
    input Real y;
    input Real z;
    input Real t;
    input Real lookBack "s; the filters' length is added";
    output Real distance;
  external "C" distance = vmt_cnc_contour_error(program, x, y, z, t, lookBack) annotation(Library = {"vmtcnc", "vmtmachining"});
  end contourError;

  function duration "Time until the motion rests at the program's end"
    input Program program;
    output Real T;
  external "C" T = vmt_cnc_duration(program) annotation(Library = {"vmtcnc", "vmtmachining"});
  end duration;
  annotation(Documentation(info = "<html>
<p>External objects (MLS 12.9.7) over libvmtcnc (runtime/cnc/CncCApi.h); docs/cnc.md describes the
planner and the interpolator.</p>
</html>"));
end Interpolation;
