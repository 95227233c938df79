// The few macros that let a header be valid both as C++17 and as GLSL 4.50 (the ring
// record and vertex layouts are shared with the compute kernels, DESIGN.md section 9):
// POM_CONST declares a constant, POM_FN a small helper function, POM_PRECISE marks a
// float result the shader compiler must not rearrange (GLSL `precise`), and `uint` is the
// 32-bit unsigned type in both languages. Keep this file free of anything else.
#ifndef POM_DUAL_LANGUAGE_H
#define POM_DUAL_LANGUAGE_H

#ifdef __cplusplus
#include <cstdint>
namespace pom::records {
typedef uint32_t uint;
}
#define POM_CONST static constexpr
#define POM_FN constexpr
#define POM_PRECISE
#else
#define POM_CONST const
#define POM_FN
#define POM_PRECISE precise
#endif

#endif  // POM_DUAL_LANGUAGE_H
