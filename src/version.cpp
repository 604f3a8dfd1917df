// The version of the library linked at run time (mslv/version.hpp, configured from CMakeLists.txt).
#include "mslv/version.hpp"

namespace mslv {
const char* library_version() { return MSLV_VERSION_STRING; }
}  // namespace mslv
