// The runtime's algorithms at S = double, compiled once for the programs built with
// EOMGEN_EXTERN_DOUBLE (eomgen/runtime.hpp): the generator and the test suites.
#define EOMGEN_INSTANTIATE_DOUBLE
#include "eomgen/runtime.hpp"
