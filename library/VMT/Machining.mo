within VMT;
package Machining "Cutting forces of the machining engine (libvmtmachining) as external objects and functions"
  class CuttingProcess "A box of stock, a cutter on a vertical spindle (axis +z) and the mechanistic milling force model"
    extends ExternalObject;
    function constructor "Builds the stock, the tool and the force model (engine units: mm, degrees, N/mm^2, N/mm)"
      input Real xMin "stock box, mm";
      input Real yMin;
      input Real zMin;
      input Real xMax;
      input Real yMax;
      input Real zMax;
      input Real resolution "dexel spacing, mm";
      input Integer toolShape "1 flat, 2 bull-nose, 3 ball end mill";
      input Real diameter "mm";
      input Integer flutes;
      input Real helixAngle "degrees";
      input Real fluteLength "mm";
      input Real cornerRadius "mm (bull-nose only)";
      input Real Ktc "tangential shear coefficient, N/mm^2";
      input Real Krc "radial shear coefficient, N/mm^2";
      input Real Kac "axial shear coefficient, N/mm^2";
      input Real Kte "tangential edge coefficient, N/mm";
      input Real Kre "radial edge coefficient, N/mm";
      input Real Kae "axial edge coefficient, N/mm";
      input Real x0 "initial tip position, mm (not cut)";
      input Real y0;
      input Real z0;
      input String stlFile "the machined part, written when the object is destroyed (\"\" for none)";
      output CuttingProcess process;
    external "C" process = vmt_machining_process_create(xMin, yMin, zMin, xMax, yMax, zMax, resolution, toolShape, diameter,
      flutes, helixAngle, fluteLength, cornerRadius, Ktc, Krc, Kac, Kte, Kre, Kae, x0, y0, z0, stlFile)
      annotation(Library = "vmtmachining");
    end constructor;

    function destructor "Writes the STL file, if one was named, and frees the process"
      input CuttingProcess process;
    external "C" vmt_machining_process_destroy(process) annotation(Library = "vmtmachining");
    end destructor;
  end CuttingProcess;

  function updateEngagement "Removes the material swept by a straight move of the tip to (x, y, z) in mm, recomputes the engagement; returns the number of updates"
    input CuttingProcess process;
    input Real x;
    input Real y;
    input Real z;
    output Real updates;
  external "C" updates = vmt_machining_update(process, x, y, z) annotation(Library = "vmtmachining");
  end updateEngagement;

  function force "Component 1..3 of the cutting force on the tool (world frame, N), 4 the spindle torque (N.m), 5 the power (W), on the engagement of the last update"
    input CuttingProcess process;
    input Integer component;
    input Real toolRotationAngle "rad";
    input Real vx "tip velocity relative to the workpiece, mm/s";
    input Real vy;
    input Real vz;
    input Real spindleSpeed "rad/s";
    output Real value;
  external "C" value = vmt_machining_force(process, component, toolRotationAngle, vx, vy, vz, spindleSpeed)
    annotation(Library = "vmtmachining");
    annotation(derivative = forceDerivative);
  end force;

  function forceDerivative "The derivative of force (MLS 12.7.1): its change along the arguments' derivatives, by a difference in the engine"
    input CuttingProcess process;
    input Integer component;
    input Real toolRotationAngle "rad";
    input Real vx "mm/s";
    input Real vy;
    input Real vz;
    input Real spindleSpeed "rad/s";
    input Real dToolRotationAngle;
    input Real dvx;
    input Real dvy;
    input Real dvz;
    input Real dSpindleSpeed;
    output Real dValue;
  external "C" dValue = vmt_machining_force_derivative(process, component, toolRotationAngle, vx, vy, vz, spindleSpeed,
    dToolRotationAngle, dvx, dvy, dvz, dSpindleSpeed) annotation(Library = "vmtmachining");
  end forceDerivative;

  model MillingForce "Cutting force on a milling tool moving through a box of stock: tip position, velocity and spindle angle in, force out"
    parameter Units.Position stockMin[3] = {0, -0.02, -0.01} "lower corner of the stock box";
    parameter Units.Position stockMax[3] = {0.05, 0.02, 0} "upper corner of the stock box";
    parameter Units.Length resolution = 1e-4 "dexel spacing of the workpiece model";
    parameter Integer toolShape = 1 "1 flat, 2 bull-nose, 3 ball end mill";
    parameter Units.Length toolDiameter = 0.01;
    parameter Integer flutes = 3;
    parameter Real helixAngle(unit = "deg") = 30;
    parameter Units.Length fluteLength = 0.02;
    parameter Units.Length cornerRadius = 0 "bull-nose tools only";
    // Al7075-T6 with carbide tools, dry: Chinese Journal of Mechanical Engineering 34 (2021),
    // doi 10.1186/s10033-021-00536-9, Table 5 (as runtime/machining/CuttingCoefficients.cpp).
    parameter Real Ktc(unit = "N/m2") = 767.01e6 "tangential shear coefficient";
    parameter Real Krc(unit = "N/m2") = 168.8e6 "radial shear coefficient";
    parameter Real Kac(unit = "N/m2") = 222e6 "axial shear coefficient";
    parameter Real Kte(unit = "N/m") = 27.7e3 "tangential edge coefficient";
    parameter Real Kre(unit = "N/m") = 26.6e3 "radial edge coefficient";
    parameter Real Kae(unit = "N/m") = 0.7e3 "axial edge coefficient";
    parameter Units.Position tipStart[3] = {-0.01, 0, 0} "tip position before the first update (not cut)";
    parameter Units.Time updateInterval = 1e-3 "time between engagement updates (material removal and TWE)";
    parameter String stlFile = "" "the machined part as STL, written at the end of the run (\"\" for none)";
    Control.RealInput x(unit = "m") "tip position relative to the workpiece";
    Control.RealInput y(unit = "m");
    Control.RealInput z(unit = "m");
    Control.RealInput vx(unit = "m/s") "tip velocity relative to the workpiece";
    Control.RealInput vy(unit = "m/s");
    Control.RealInput vz(unit = "m/s");
    Control.RealInput phi(unit = "rad") "spindle (tool rotation) angle";
    Control.RealInput w(unit = "rad/s") "spindle speed";
    Control.RealOutput Fx(unit = "N") "cutting force on the tool";
    Control.RealOutput Fy(unit = "N");
    Control.RealOutput Fz(unit = "N");
    Control.RealOutput torque(unit = "N.m") "spindle torque of the cut";
    Real updates "engagement updates so far";
  protected
    parameter CuttingProcess process = CuttingProcess(1e3 * stockMin[1], 1e3 * stockMin[2], 1e3 * stockMin[3],
      1e3 * stockMax[1], 1e3 * stockMax[2], 1e3 * stockMax[3], 1e3 * resolution, toolShape, 1e3 * toolDiameter, flutes,
      helixAngle, 1e3 * fluteLength, 1e3 * cornerRadius, 1e-6 * Ktc, 1e-6 * Krc, 1e-6 * Kac, 1e-3 * Kte, 1e-3 * Kre,
      1e-3 * Kae, 1e3 * tipStart[1], 1e3 * tipStart[2], 1e3 * tipStart[3], stlFile);
  equation
    // The engagement is frozen between updates, so the residual stays smooth; an update is an event.
    when sample(0, updateInterval) then
      updates = updateEngagement(process, 1e3 * x, 1e3 * y, 1e3 * z);
    end when;
    Fx = force(process, 1, phi, 1e3 * vx, 1e3 * vy, 1e3 * vz, w);
    Fy = force(process, 2, phi, 1e3 * vx, 1e3 * vy, 1e3 * vz, w);
    Fz = force(process, 3, phi, 1e3 * vx, 1e3 * vy, 1e3 * vz, w);
    torque = force(process, 4, phi, 1e3 * vx, 1e3 * vy, 1e3 * vz, w);
    annotation(Documentation(info = "<html>
<p>The machining engine (docs/machining.md) through its C API (runtime/machining/MachiningCApi.h):
the constructor builds the stock box, the cutter and the force model; every
<code>updateInterval</code> the material swept by the straight move since the last update is removed
and the tool-workpiece engagement recomputed at the new tip position; in between, the forces come
from the mechanistic model (Altintas) on that frozen engagement, at the spindle angle
<code>phi</code>, with the chip load from the feed velocity and the spindle speed. The spindle is
vertical (tool axis +z), a limit of the C API. SI units outside, the engine's mm inside.</p>
</html>"));
  end MillingForce;
  annotation(Documentation(info = "<html>
<p>External objects (MLS 12.9.7) over libvmtmachining, linked from the build's library directory
(vmtc adds it to the linker's search path).</p>
</html>"));
end Machining;
