/*
 * output_hdf5.h -- HDF5 particle output with an XDMF sidecar for ParaView.
 */
#ifndef SCOURSPH_OUTPUT_HDF5_H
#define SCOURSPH_OUTPUT_HDF5_H

struct sim;

/* Close an open output without renaming it (used when a simulation is destroyed mid-run). */
void output_hdf5_abort(struct sim *s);

#endif
