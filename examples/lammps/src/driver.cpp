// lmp_epcontact: the stock LAMMPS executable's main() plus one call that registers the epcontact styles.
// Same command line as `lmp` (-in FILE, -var NAME VALUE, -log FILE, -screen ...), same input language.
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "register_styles.hpp"

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    epc_lammps_register(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
