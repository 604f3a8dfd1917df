#pragma once
// Optimised kernels for SUNDIALS serial vectors (private to src/: includes SUNDIALS).
#include <sundials/sundials_nvector.h>

namespace mslv::detail {

/// Replaces the arithmetic operations of serial vector `v` (and of every vector CVODE clones
/// from it) with kernels compiled here. Debian's libsundials is built without optimisation, and
/// for a 14-component state its vector operations dominated the run time. Same mathematics;
/// results are deterministic (not necessarily bit-identical to SUNDIALS' own kernels).
void install_fast_serial_kernels(N_Vector v);

}  // namespace mslv::detail
