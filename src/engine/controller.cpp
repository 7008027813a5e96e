#include "engine/controller.h"

#include "common/check.h"
#include "numeric/det_math.h"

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

// One layer: out[j] = tanh(sum_i w[j*(n+1)+i] * in[i] + w[j*(n+1)+n]), each sum in index order.
// Four units are summed side by side: every sum keeps its own order (so its bits), and the four
// independent dependency chains keep the CPU busy instead of waiting on one chain of adds.
void Layer(const double* weights, const double* in, std::uint32_t n_in, double* out,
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
    out[j] = dm::Tanh(s0 + w0[n_in]);  // bias unit, value 1.0
    out[j + 1] = dm::Tanh(s1 + w1[n_in]);
    out[j + 2] = dm::Tanh(s2 + w2[n_in]);
    out[j + 3] = dm::Tanh(s3 + w3[n_in]);
  }
  for (; j < n_out; ++j) {
    const double* w = weights + j * stride;
    double sum = 0.0;
    for (std::uint32_t i = 0; i < n_in; ++i) sum += w[i] * in[i];
    out[j] = dm::Tanh(sum + w[n_in]);
  }
}

}  // namespace

void EvaluateFirstLayer(const ControllerShape& shape, const double* weights, const double* inputs,
                        double* first) {
  Layer(weights, inputs, shape.inputs, first, shape.hidden == 0 ? shape.outputs : shape.hidden);
}

void EvaluateSecondLayer(const ControllerShape& shape, const double* weights,
                         const double* hidden, double* outputs) {
  MEDEA_CHECK(shape.hidden > 0);
  Layer(weights + static_cast<std::size_t>(shape.inputs + 1) * shape.hidden, hidden, shape.hidden,
        outputs, shape.outputs);
}

void EvaluateController(const ControllerShape& shape, const double* weights, const double* inputs,
                        double* outputs, double* scratch) {
  if (shape.hidden == 0) {
    EvaluateFirstLayer(shape, weights, inputs, outputs);
    return;
  }
  EvaluateFirstLayer(shape, weights, inputs, scratch);
  EvaluateSecondLayer(shape, weights, scratch, outputs);
}

}  // namespace medea
