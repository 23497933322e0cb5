// The contact + erosion run of tests/mpi_contact_erosion.cc (a sphere struck
// by the rigid plate, elements eroding and the partition rebalancing between
// ranks; its checks against the serial run), built with the sanitizers.
#include "../mpi_contact_erosion.cc"
