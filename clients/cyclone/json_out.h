#ifndef CONTIMO_CYCLONE_JSON_OUT_H
#define CONTIMO_CYCLONE_JSON_OUT_H
/* Just enough JSON writing for contimo-cyclone's output: keys, strings, numbers that read back to the same double
 * (%.17g), arrays of doubles. The caller writes the punctuation between members. */

#include <stdio.h>
#include <stdint.h>

void json_string(FILE* f, const char* s);
void json_key(FILE* f, const char* key); /* "key": */
void json_double(FILE* f, double x);     /* null for NaN and infinities, which JSON cannot hold */
void json_doubles(FILE* f, const double* x, uint32_t n);
void json_matrix3(FILE* f, const double* row_major); /* [[r0],[r1],[r2]] */

#endif
