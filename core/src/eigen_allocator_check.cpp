// wallslam builds Eigen with glibc's malloc as its aligned allocator
// (EIGEN_MALLOC_ALREADY_ALIGNED=1, the top-level CMakeLists.txt says why).
// That is right only while Eigen needs no more alignment than malloc gives.

#include <Eigen/Core>
#include <cstddef>

static_assert(EIGEN_MALLOC_ALREADY_ALIGNED == 1, "wallslam expects EIGEN_MALLOC_ALREADY_ALIGNED=1 (see CMakeLists.txt)");
static_assert(EIGEN_MAX_ALIGN_BYTES <= alignof(std::max_align_t),
              "Eigen needs more alignment than malloc gives (built with wider SIMD, e.g. -march=native?): "
              "EIGEN_MALLOC_ALREADY_ALIGNED=1 would be wrong; build without it");
