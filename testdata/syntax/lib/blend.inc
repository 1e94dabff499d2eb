; Blend helpers for the shaders of this folder (an include file: ';' comments, a guard,
; object-like and function-like macros).
#ifndef SYNTAX_BLEND_INC
#define SYNTAX_BLEND_INC

#define BASE t0
#define TINT c1

// MODULATE2X(dst, a, b): dst = 2 a b
#define MODULATE2X(d, a, b) mul_x2 d, a, b

#endif
