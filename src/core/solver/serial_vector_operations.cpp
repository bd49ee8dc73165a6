#include "core/solver/serial_vector_operations.hpp"

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>

namespace buoysim {

namespace {

double* data(N_Vector v) { return NV_DATA_S(v); }
sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

// z = a x + b y, with the serial vector's formula in each case: y += a x when z is y and b = 1
// (and its mirror), x + y, x - y, c x + y, c x - y, a (x + y), a (x - y), else a x + b y.
void linearSum(sunrealtype a, N_Vector xVector, sunrealtype b, N_Vector yVector, N_Vector zVector) {
  const sunindextype n = length(zVector);
  double* z = data(zVector);
  if (b == 1.0 && zVector == yVector) {
    const double* x = data(xVector);
    if (a == 1.0)
      for (sunindextype j = 0; j < n; ++j) z[j] += x[j];
    else if (a == -1.0)
      for (sunindextype j = 0; j < n; ++j) z[j] -= x[j];
    else
      for (sunindextype j = 0; j < n; ++j) z[j] += a * x[j];
    return;
  }
  if (a == 1.0 && zVector == xVector) {
    linearSum(b, yVector, 1.0, xVector, zVector);
    return;
  }
  const double* x = data(xVector);
  const double* y = data(yVector);
  if (a == 1.0 && b == 1.0) {
    for (sunindextype j = 0; j < n; ++j) z[j] = x[j] + y[j];
  } else if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const double* plus = a == 1.0 ? x : y;
    const double* minus = a == 1.0 ? y : x;
    for (sunindextype j = 0; j < n; ++j) z[j] = plus[j] - minus[j];
  } else if (a == 1.0 || b == 1.0) {
    const double c = a == 1.0 ? b : a;
    const double* scaled = a == 1.0 ? y : x;
    const double* added = a == 1.0 ? x : y;
    for (sunindextype j = 0; j < n; ++j) z[j] = c * scaled[j] + added[j];
  } else if (a == -1.0 || b == -1.0) {
    const double c = a == -1.0 ? b : a;
    const double* scaled = a == -1.0 ? y : x;
    const double* subtracted = a == -1.0 ? x : y;
    for (sunindextype j = 0; j < n; ++j) z[j] = c * scaled[j] - subtracted[j];
  } else if (a == b) {
    for (sunindextype j = 0; j < n; ++j) z[j] = a * (x[j] + y[j]);
  } else if (a == -b) {
    for (sunindextype j = 0; j < n; ++j) z[j] = a * (x[j] - y[j]);
  } else {
    for (sunindextype j = 0; j < n; ++j) z[j] = a * x[j] + b * y[j];
  }
}

void setConstant(sunrealtype c, N_Vector zVector) { std::fill(data(zVector), data(zVector) + length(zVector), c); }

void product(N_Vector xVector, N_Vector yVector, N_Vector zVector) {
  const double *x = data(xVector), *y = data(yVector);
  double* z = data(zVector);
  for (sunindextype j = 0, n = length(zVector); j < n; ++j) z[j] = x[j] * y[j];
}

void quotient(N_Vector xVector, N_Vector yVector, N_Vector zVector) {
  const double *x = data(xVector), *y = data(yVector);
  double* z = data(zVector);
  for (sunindextype j = 0, n = length(zVector); j < n; ++j) z[j] = x[j] / y[j];
}

// c x (the serial vector's copy for c = 1 and negation for c = -1 are the same numbers).
void scale(sunrealtype c, N_Vector xVector, N_Vector zVector) {
  const double* x = data(xVector);
  double* z = data(zVector);
  for (sunindextype j = 0, n = length(zVector); j < n; ++j) z[j] = c * x[j];
}

void absolute(N_Vector xVector, N_Vector zVector) {
  const double* x = data(xVector);
  double* z = data(zVector);
  for (sunindextype j = 0, n = length(zVector); j < n; ++j) z[j] = std::abs(x[j]);
}

void inverse(N_Vector xVector, N_Vector zVector) {
  const double* x = data(xVector);
  double* z = data(zVector);
  for (sunindextype j = 0, n = length(zVector); j < n; ++j) z[j] = 1.0 / x[j];
}

void addConstant(N_Vector xVector, sunrealtype b, N_Vector zVector) {
  const double* x = data(xVector);
  double* z = data(zVector);
  for (sunindextype j = 0, n = length(zVector); j < n; ++j) z[j] = x[j] + b;
}

sunrealtype maxNorm(N_Vector xVector) {
  const double* x = data(xVector);
  double largest = 0.0;
  for (sunindextype j = 0, n = length(xVector); j < n; ++j) largest = std::max(largest, std::abs(x[j]));
  return largest;
}

// z = sum_i c_i X_i as CVODE's fallback forms it: z = c_0 X_0, then z += c_i X_i.
int linearCombination(int count, sunrealtype* c, N_Vector* xVectors, N_Vector zVector) {
  scale(c[0], xVectors[0], zVector);
  for (int i = 1; i < count; ++i) linearSum(c[i], xVectors[i], 1.0, zVector, zVector);
  return 0;
}

// Z_i = a_i x + Y_i.
int scaleAddMulti(int count, sunrealtype* a, N_Vector xVector, N_Vector* yVectors, N_Vector* zVectors) {
  for (int i = 0; i < count; ++i) linearSum(a[i], xVector, 1.0, yVectors[i], zVectors[i]);
  return 0;
}

int linearSumVectorArray(int count, sunrealtype a, N_Vector* xVectors, sunrealtype b, N_Vector* yVectors,
                         N_Vector* zVectors) {
  for (int i = 0; i < count; ++i) linearSum(a, xVectors[i], b, yVectors[i], zVectors[i]);
  return 0;
}

int scaleVectorArray(int count, sunrealtype* c, N_Vector* xVectors, N_Vector* zVectors) {
  for (int i = 0; i < count; ++i) scale(c[i], xVectors[i], zVectors[i]);
  return 0;
}

}  // namespace

void installSerialVectorOperations(N_Vector vector) {
  N_Vector_Ops ops = vector->ops;
  ops->nvlinearsum = linearSum;
  ops->nvconst = setConstant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = addConstant;
  ops->nvmaxnorm = maxNorm;
  ops->nvlinearcombination = linearCombination;
  ops->nvscaleaddmulti = scaleAddMulti;
  ops->nvlinearsumvectorarray = linearSumVectorArray;
  ops->nvscalevectorarray = scaleVectorArray;
}

}  // namespace buoysim
