// The contact + erosion run of tests/mpi_contact_erosion.cc (a sphere struck
// by the rigid plate, elements eroding and the partition rebalancing between
// ranks; its checks against the serial run), built with the sanitizers.
#include <mpi.h>
#include <sanitizer/lsan_interface.h>

// LeakSanitizer looks for leaks when the process exits, after MPI_Finalize
// has unloaded Open MPI's components, and MPI_Init loads and unloads those
// it does not select: their allocations then come from "<unknown module>"
// and cannot be suppressed by name. Through the MPI profiling interface,
// what MPI allocates in its initialisation is not tracked, and the check
// runs just before MPI_Finalize, while everything MPI holds is reachable:
// what is reported is a leak (ours, or of a library named in lsan.supp).
extern "C" int
MPI_Init(int *argc, char ***argv)
{
  __lsan_disable();
  const int result = PMPI_Init(argc, argv);
  __lsan_enable();
  return result;
}

extern "C" int
MPI_Init_thread(int *argc, char ***argv, int required, int *provided)
{
  __lsan_disable();
  const int result = PMPI_Init_thread(argc, argv, required, provided);
  __lsan_enable();
  return result;
}

extern "C" int
MPI_Finalize()
{
  __lsan_do_leak_check();
  return PMPI_Finalize();
}

#include "../mpi_contact_erosion.cc"
