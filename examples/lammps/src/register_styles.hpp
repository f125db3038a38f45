// The one entry point of libepcontact_lammps: adds pair_style epcontact, fix epcontact/wall and the internal
// history fix to the LAMMPS instance `lammps` (a LAMMPS_NS::LAMMPS*). Returns 0, or -1 for a null pointer.
#pragma once

#define EPC_LAMMPS_EXPORT __attribute__((visibility("default")))

extern "C" EPC_LAMMPS_EXPORT int epc_lammps_register(void* lammps);
