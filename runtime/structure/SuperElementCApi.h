/* The super-element file as Modelica external objects and functions (library/VMT/Structure.mo):
 * a model opens a .vmtse file once, when its external objects are constructed, and reads the
 * reduced matrices' entries by index (1-based, as in Modelica). A file that cannot be read, or whose
 * sizes differ from the ones the model declares, ends the simulation through vmt_external_error
 * (external/ExternalFunctions.h) with the file and what differs. */
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

void* vmt_superelement_open(const char* path, int nodes, int modes);
void vmt_superelement_close(void* element);
/* Kbb~(i, j), Mbb~(i, j), i, j in 1 .. 6 nodes. */
double vmt_superelement_stiffness(void* element, int i, int j);
double vmt_superelement_mass(void* element, int i, int j);
/* Mbm(i, k), k in 1 .. modes. */
double vmt_superelement_coupling(void* element, int i, int k);
/* The fixed-interface frequency of mode k [Hz]. */
double vmt_superelement_frequency(void* element, int k);

#ifdef __cplusplus
}
#endif
