/*
 * output_hdf5.h -- HDF5 particle output with an XDMF sidecar for ParaView.
 */
#ifndef SCOURSPH_OUTPUT_HDF5_H
#define SCOURSPH_OUTPUT_HDF5_H

struct sim;

/* Close an open output without renaming it (used when a simulation is destroyed mid-run). */
void output_hdf5_abort(struct sim *s);

/* Append the current state as the next frame (sph_output_frame, api.c, refreshes the derived
 * fields first): particle fields, diagnostics, bodies, probes and gauges, then flush and
 * rewrite the XDMF sidecar. */
int output_hdf5_write_frame(struct sim *s);

#endif
