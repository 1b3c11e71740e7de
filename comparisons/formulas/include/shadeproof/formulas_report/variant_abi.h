/* The C ABI of a user's variant for `shadeproof formulas --variant NAME=LIB.so`
 * (docs/formulas.md, "Your own variants"). The library exports
 *
 *   int shadeproof_variant_abi(void);    returns SHADEPROOF_VARIANT_ABI
 *
 * and, for each formula it implements (the names `shadeproof formulas --list` prints), one
 *
 *   void shadeproof_variant_<formula>(const float* in, const float* params, float* out);
 *
 * with the formula's inputs, parameters and outputs as flat float arrays in the order the
 * report's "Inputs" line gives (vectors as x, y, z). For example blinn_specular: in = N (3),
 * H (3); params = n (1); out = (N·H)^n (1). A formula without its function is skipped, and the
 * report says so. A function is called from one thread; it may keep no state between calls.
 */
#ifndef SHADEPROOF_FORMULAS_REPORT_VARIANT_ABI_H
#define SHADEPROOF_FORMULAS_REPORT_VARIANT_ABI_H

#define SHADEPROOF_VARIANT_ABI 1

#ifdef __cplusplus
extern "C" {
#endif

typedef int (*shadeproof_variant_abi_fn)(void);
typedef void (*shadeproof_variant_fn)(const float* in, const float* params, float* out);

#ifdef __cplusplus
}
#endif

#endif
