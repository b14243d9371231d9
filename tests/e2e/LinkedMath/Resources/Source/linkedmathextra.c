/* Built by tests/e2e/run_e2e.py (case linked_library) into Resources/Extra. */
double linked_math_doubled(double x) { return 2 * x; }
double linked_math_tripled(double x) { return 3 * x; }
