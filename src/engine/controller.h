// The robot controller: a multilayer perceptron with bias units and tanh activations (SPEC 4).
//
// Weight layout (the genome, before sigma), fixed because logs store weights in this order:
//   with hidden units:  for each hidden unit h: inputs[0..n_in) then bias   -> (n_in+1) * H
//                       for each output o:     hidden[0..H) then bias       -> (H+1) * n_out
//   without (H = 0):    for each output o:     inputs[0..n_in) then bias    -> (n_in+1) * n_out
// Every sum runs in index order in a plain loop (no Eigen, no SIMD reductions), so the result is
// the same at every -march level.
#pragma once

#include <cstdint>
#include <vector>

#include "scenario/scenario_spec.h"

namespace medea {

struct ControllerShape {
  std::uint32_t inputs = 0;
  std::uint32_t hidden = 0;
  std::uint32_t outputs = 0;

  std::uint32_t WeightCount() const {
    if (hidden == 0) return (inputs + 1) * outputs;
    return (inputs + 1) * hidden + (hidden + 1) * outputs;
  }
};

// Number of controller inputs a group contributes.
std::uint32_t InputGroupWidth(InputGroup group);

// Computes outputs[0..shape.outputs) from inputs[0..shape.inputs).
// REQUIRES: weights has shape.WeightCount() values; scratch has room for shape.hidden values.
void EvaluateController(const ControllerShape& shape, const double* weights, const double* inputs,
                        double* outputs, double* scratch);

// The same in two halves, for a caller that evaluates many robots: every robot's first layer,
// then every robot's second. One robot's output layer waits on a long chain (its hidden sums,
// then their tanh), and robot by robot that chain is most of the controller's time; taking the
// layers in turn over all robots leaves the CPU independent work. Same operations, same bits.
// The first layer writes the hidden units (shape.hidden values) or, without hidden units, the
// outputs; the second, only called when shape.hidden > 0, reads them and writes the outputs.
void EvaluateFirstLayer(const ControllerShape& shape, const double* weights, const double* inputs,
                        double* first);
void EvaluateSecondLayer(const ControllerShape& shape, const double* weights,
                         const double* hidden, double* outputs);

}  // namespace medea
