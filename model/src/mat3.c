/* 3x3 linear algebra for the model's small matrices (H, I, C, T_i). */
#include "internal.h"

#include <math.h>

double tsk__inv3(const double a[3][3], double inv[3][3]) {
  const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  if (det == 0.0 || !isfinite(det)) return 0.0;
  const double k = 1.0 / det;
  inv[0][0] = c00 * k;
  inv[1][0] = c01 * k;
  inv[2][0] = c02 * k;
  inv[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * k;
  inv[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * k;
  inv[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * k;
  inv[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * k;
  inv[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * k;
  inv[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * k;
  return det;
}

void tsk__mul3(const double a[3][3], const double b[3][3], double out[3][3]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
}

void tsk__add_at_m_b(const double a[3][3], const double m[3], const double b[3][3],
                     double out[3][3]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      out[i][j] += a[0][i] * m[0] * b[0][j] + a[1][i] * m[1] * b[1][j] + a[2][i] * m[2] * b[2][j];
}

void tsk__mulv3(const double a[3][3], const double x[3], double y[3]) {
  for (int i = 0; i < 3; i++) y[i] = a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2];
}

int tsk__solve_spd3(const double a[3][3], const double b[3], double x[3]) {
  /* Cholesky a = L L^T: I(q) is SPD, and a failed pivot is a real error. */
  double l[3][3] = {{0}};
  for (int j = 0; j < 3; j++) {
    double d = a[j][j];
    for (int k = 0; k < j; k++) d -= l[j][k] * l[j][k];
    if (!(d > 0.0)) return TSK_ESINGULAR;
    l[j][j] = sqrt(d);
    for (int i = j + 1; i < 3; i++) {
      double s = a[i][j];
      for (int k = 0; k < j; k++) s -= l[i][k] * l[j][k];
      l[i][j] = s / l[j][j];
    }
  }
  double y[3];
  for (int i = 0; i < 3; i++) {
    double s = b[i];
    for (int k = 0; k < i; k++) s -= l[i][k] * y[k];
    y[i] = s / l[i][i];
  }
  for (int i = 2; i >= 0; i--) {
    double s = y[i];
    for (int k = i + 1; k < 3; k++) s -= l[k][i] * x[k];
    x[i] = s / l[i][i];
  }
  return TSK_OK;
}
