/* The CNC interpolator as C functions, for Modelica external objects and functions
 * (library/VMT/CNC/Interpolation.mo, MLS 12.9).
 *
 * One handle is one NC program read, planned and interpolated for a machine's axis limits
 * (runtime/cnc/NcProgram.h). Axes 1..6: X, Y, Z (m, m/s, m/s^2, m/s^3) and A, B, C (rad, rad/s,
 * rad/s^2, rad/s^3).
 *
 *   vmt_cnc_program_create    the constructor: reads and plans the G-code file; every error of the
 *                             program ("file:line: error: ...") or of the limits ends the run
 *                             before the simulation starts
 *   vmt_cnc_program_destroy   the destructor
 *   vmt_cnc_setpoint          position (order 0), velocity (1), acceleration (2) or jerk (3) of
 *                             axis 1..6 (X, Y, Z, A, B, C) at a time; pure, for the equations
 *   vmt_cnc_spindle_speed     the spindle command, rad/s (positive M3, negative M4)
 *   vmt_cnc_tool              the tool in the spindle
 *   vmt_cnc_contour_error     distance of a machine point from the programmed path
 *   vmt_cnc_duration          time until the motion rests at the program's end
 *
 * Bad arguments end the simulation through vmt_external_error with the function's name. */
#ifndef VMT_CNC_C_API_H
#define VMT_CNC_C_API_H

#ifdef __cplusplus
extern "C" {
#endif

/* The origin, velocity, acceleration and jerk limits per axis X, Y, Z, A, B, C. */
void* vmt_cnc_program_create(const char* file, double originX, double originY, double originZ, double originA, double originB,
                             double originC, double velocityX, double velocityY, double velocityZ, double velocityA,
                             double velocityB, double velocityC, double accelerationX, double accelerationY,
                             double accelerationZ, double accelerationA, double accelerationB, double accelerationC,
                             double jerkX, double jerkY, double jerkZ, double jerkA, double jerkB, double jerkC,
                             double contourTolerance_m, double feedOverride, double toolChangeTime_s);
void vmt_cnc_program_destroy(void* program);
double vmt_cnc_setpoint(void* program, int axis, int order, double time_s);
double vmt_cnc_spindle_speed(void* program, double time_s);
int vmt_cnc_tool(void* program, double time_s);
double vmt_cnc_contour_error(void* program, double x_m, double y_m, double z_m, double time_s, double lookBack_s);
double vmt_cnc_duration(void* program);

#ifdef __cplusplus
}
#endif

#endif
