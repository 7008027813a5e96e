// The robot controller: a multilayer perceptron with bias units and tanh activations
// (docs/model.md, "The controller").
//
// Weight layout (the genome, before sigma), fixed because logs store weights in this order:
//   with hidden units:  for each hidden unit h: inputs[0..n_in) then bias   -> (n_in+1) * H
//                       for each output o:     hidden[0..H) then bias       -> (H+1) * n_out
//   without (H = 0):    for each output o:     inputs[0..n_in) then bias    -> (n_in+1) * n_out
// Every sum runs in index order in a plain loop (no Eigen, no SIMD reductions), so the result is
// the same at every -march level.
#pragma once

#include <cstddef>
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

// The same in pieces, for a caller that evaluates many robots: every robot's first-layer sums,
// then the activation over all of them at once (vector code without branches: see
// numeric/tanh_array.h), then the second layer likewise. Robot by robot, each output waited on
// a long chain (its hidden sums, then their tanh, each with an unpredictable branch); in pieces
// the CPU has independent work. Same operations, same bits as EvaluateController.
// A layer's sums include its bias. The first layer has shape.hidden units or, without hidden
// units, shape.outputs; SecondLayerSums is only called when shape.hidden > 0.
void FirstLayerSums(const ControllerShape& shape, const double* weights, const double* inputs,
                    double* sums);
void SecondLayerSums(const ControllerShape& shape, const double* weights, const double* hidden,
                     double* sums);
// The activation, tanh, on values[0, n) in place.
void Activate(double* values, std::size_t n);

}  // namespace medea
