/*
 * output_hdf5.h -- HDF5 particle output with an XDMF sidecar for ParaView.
 */
#ifndef SCOURSPH_OUTPUT_HDF5_H
#define SCOURSPH_OUTPUT_HDF5_H

struct sim;

/* Let an open output go, its frames folder as it is (a simulation destroyed mid-run). */
void output_hdf5_abort(struct sim *s);

/* Write the current state as the next frame file (sph_output_frame, api.c, refreshes the
 * derived fields first): particle fields and the rows of the diagnostics, bodies, probes and
 * gauges, then rewrite the XDMF sidecar. */
int output_hdf5_write_frame(struct sim *s);

#endif
