#include "engine/controller.h"

#include "common/check.h"
#include "numeric/tanh_array.h"

namespace medea {

std::uint32_t InputGroupWidth(InputGroup group) {
  switch (group) {
    case InputGroup::kProximity: return 8;
    case InputGroup::kSun: return 2;
    case InputGroup::kFood: return 2;
    case InputGroup::kEnergy: return 1;
  }
  MEDEA_CHECK(false);
  return 0;
}

namespace {

// One layer's sums: out[j] = sum_i w[j*(n+1)+i] * in[i] + w[j*(n+1)+n], each sum in index order
// (the bias unit, value 1.0, last). Four units are summed side by side: every sum keeps its own
// order (so its bits), and the four independent dependency chains keep the CPU busy instead of
// waiting on one chain of adds.
void LayerSums(const double* weights, const double* in, std::uint32_t n_in, double* out,
               std::uint32_t n_out) {
  const std::size_t stride = std::size_t{n_in} + 1;
  std::uint32_t j = 0;
  for (; j + 4 <= n_out; j += 4) {
    const double* w0 = weights + j * stride;
    const double* w1 = w0 + stride;
    const double* w2 = w1 + stride;
    const double* w3 = w2 + stride;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (std::uint32_t i = 0; i < n_in; ++i) {
      const double x = in[i];
      s0 += w0[i] * x;
      s1 += w1[i] * x;
      s2 += w2[i] * x;
      s3 += w3[i] * x;
    }
    out[j] = s0 + w0[n_in];
    out[j + 1] = s1 + w1[n_in];
    out[j + 2] = s2 + w2[n_in];
    out[j + 3] = s3 + w3[n_in];
  }
  for (; j < n_out; ++j) {
    const double* w = weights + j * stride;
    double sum = 0.0;
    for (std::uint32_t i = 0; i < n_in; ++i) sum += w[i] * in[i];
    out[j] = sum + w[n_in];
  }
}

}  // namespace

void FirstLayerSums(const ControllerShape& shape, const double* weights, const double* inputs,
                    double* sums) {
  LayerSums(weights, inputs, shape.inputs, sums, shape.hidden == 0 ? shape.outputs : shape.hidden);
}

void SecondLayerSums(const ControllerShape& shape, const double* weights, const double* hidden,
                     double* sums) {
  MEDEA_CHECK(shape.hidden > 0);
  LayerSums(weights + static_cast<std::size_t>(shape.inputs + 1) * shape.hidden, hidden,
            shape.hidden, sums, shape.outputs);
}

void Activate(double* values, std::size_t n) { dm::TanhArray(values, n); }

void EvaluateController(const ControllerShape& shape, const double* weights, const double* inputs,
                        double* outputs, double* scratch) {
  if (shape.hidden == 0) {
    FirstLayerSums(shape, weights, inputs, outputs);
    Activate(outputs, shape.outputs);
    return;
  }
  FirstLayerSums(shape, weights, inputs, scratch);
  Activate(scratch, shape.hidden);
  SecondLayerSums(shape, weights, scratch, outputs);
  Activate(outputs, shape.outputs);
}

}  // namespace medea
