#include "json_out.h"

#include <math.h>

void json_string(FILE* f, const char* s) {
  fputc('"', f);
  for (const unsigned char* p = (const unsigned char*)(s ? s : ""); *p; ++p) {
    if (*p == '"' || *p == '\\') fprintf(f, "\\%c", *p);
    else if (*p == '\n') fputs("\\n", f);
    else if (*p < 0x20) fprintf(f, "\\u%04x", *p);
    else fputc(*p, f);
  }
  fputc('"', f);
}

void json_key(FILE* f, const char* key) {
  json_string(f, key);
  fputc(':', f);
}

void json_double(FILE* f, double x) {
  if (isfinite(x)) fprintf(f, "%.17g", x);
  else fputs("null", f);
}

void json_doubles(FILE* f, const double* x, uint32_t n) {
  fputc('[', f);
  for (uint32_t i = 0; i < n; ++i) {
    if (i) fputc(',', f);
    json_double(f, x[i]);
  }
  fputc(']', f);
}

void json_matrix3(FILE* f, const double* m) {
  fputc('[', f);
  for (int r = 0; r < 3; ++r) {
    if (r) fputc(',', f);
    json_doubles(f, m + 3 * r, 3);
  }
  fputc(']', f);
}
