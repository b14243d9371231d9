/* The machining engine as C functions, for Modelica external functions and external objects
 * (library/VMT/Machining.mo, MLS 12.9).
 *
 * One handle is one cutting process: a box of stock (tri-dexel), a cutter on a vertical spindle
 * (axis +z), the cutting coefficients of the mechanistic force model and the tool's pose. Units are
 * the engine's: mm, s, rad, N, N m, W (the Modelica library converts from SI).
 *
 *   vmt_machining_process_create   the ExternalObject constructor: stock, tool, coefficients, the
 *                                  initial tip position, and the STL file written at destruction
 *                                  ("" for none)
 *   vmt_machining_process_destroy  the destructor (writes the STL file first)
 *   vmt_machining_update           removes the material swept since the last update by a straight
 *                                  move to the tip position, recomputes the engagement; for
 *                                  when-equations (sample clocks), outside the solver's iterations
 *   vmt_machining_force            one component of the cutting force on the engagement of the last
 *                                  update; pure and cheap, for the equations
 *   vmt_machining_removed_volume   material removed so far (cost proportional to the rays)
 *   vmt_machining_write_stl        the machined part as a binary STL file
 *
 * Bad arguments (a null handle, a component out of range, an invalid tool, box or resolution, a
 * file that cannot be written) end the simulation through vmt_external_error (external/ExternalFunctions.h)
 * with a message naming the function; nothing crashes and nothing returns a made-up value.
 * Calls are deterministic. Not thread-safe per handle. */
#ifndef VMT_MACHINING_C_API_H
#define VMT_MACHINING_C_API_H

#ifdef __cplusplus
extern "C" {
#endif

/* Components of vmt_machining_force. */
enum {
  VMT_MACHINING_FORCE_X = 1,  /* force on the tool, world x, N */
  VMT_MACHINING_FORCE_Y = 2,  /* world y, N */
  VMT_MACHINING_FORCE_Z = 3,  /* world z, N */
  VMT_MACHINING_TORQUE = 4,   /* spindle torque, N m */
  VMT_MACHINING_POWER = 5     /* spindle cutting power, W */
};

/* Tool shapes of vmt_machining_process_create. */
enum { VMT_MACHINING_FLAT = 1, VMT_MACHINING_BULL_NOSE = 2, VMT_MACHINING_BALL = 3 };

/* Coefficients: Ktc, Krc, Kac in N/mm^2, Kte, Kre, Kae in N/mm (CuttingCoefficients.h). The tip
 * starts at (x0, y0, z0); that pose is not cut. Returns the handle. */
void* vmt_machining_process_create(double xMin_mm, double yMin_mm, double zMin_mm, double xMax_mm, double yMax_mm,
                                   double zMax_mm, double resolution_mm, int toolShape, double diameter_mm, int flutes,
                                   double helixAngle_deg, double fluteLength_mm, double cornerRadius_mm, double Ktc,
                                   double Krc, double Kac, double Kte, double Kre, double Kae, double x0_mm, double y0_mm,
                                   double z0_mm, const char* stlFile);
void vmt_machining_process_destroy(void* process);
/* Returns the number of updates so far. */
double vmt_machining_update(void* process, double x_mm, double y_mm, double z_mm);
/* Velocity of the tip relative to the workpiece (mm/s) and spindle speed (rad/s) give the chip load. */
double vmt_machining_force(void* process, int component, double toolRotationAngle_rad, double vx_mmps, double vy_mmps,
                           double vz_mmps, double spindleSpeed_radps);
/* The directional derivative of vmt_machining_force along (dAngle, dvx, dvy, dvz, dSpeed) (the
 * Modelica derivative annotation of VMT.Machining.force): a central difference along that
 * direction; where a tooth enters or leaves the cut within the step (a jump of the force) the
 * smaller one-sided difference. */
double vmt_machining_force_derivative(void* process, int component, double toolRotationAngle_rad, double vx_mmps, double vy_mmps,
                                      double vz_mmps, double spindleSpeed_radps, double dAngle, double dvx, double dvy, double dvz,
                                      double dSpeed);
double vmt_machining_removed_volume(void* process);
void vmt_machining_write_stl(void* process, const char* path);

#ifdef __cplusplus
}
#endif

#endif
