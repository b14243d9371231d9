/* Built by tests/e2e/run_e2e.py (case linked_library) into Resources/Library/linux64. */
#include <math.h>

double linked_math_cube_root(double x) { return cbrt(x); }
