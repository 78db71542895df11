#include "pdamp/fem/frf.hpp"

#include <fmt/format.h>

#include <numbers>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/modal_receptance.hpp"

namespace pdamp::fem {

std::vector<FrfPoint> frequency_response(const ModalModel& modes, const ModalRows& in_rows, const Vector6& din,
                                         const ModalRows& out_rows, const Vector6& dout,
                                         const std::vector<double>& freqs, ResponseKind kind) {
  if (modes.rigid_modes > 0)
    throw InputError(fmt::format("frequency response: the structure has {} rigid-body mode(s) (it is not held); "
                                 "clamp a node set or add springs to ground",
                                 modes.rigid_modes));
  const Eigen::RowVectorXd a = din.transpose() * in_rows;
  const Eigen::RowVectorXd b = dout.transpose() * out_rows;
  std::vector<FrfPoint> out;
  out.reserve(freqs.size());
  for (double f : freqs) {
    const double w = 2 * std::numbers::pi * f;
    std::complex<double> h = 0;
    for (int k = 0; k < modes.num_modes(); ++k) {
      const double wk = modes.omega[k];
      h += a[k] * b[k] * modal_receptance(wk, modes.zeta[k], w);
    }
    if (kind == ResponseKind::Velocity) h *= std::complex<double>(0, w);
    if (kind == ResponseKind::Acceleration) h *= -w * w;
    out.push_back({f, h});
  }
  return out;
}

std::vector<FrfPoint> frequency_response(const ModalModel& modes, int in_node, const Vector6& din, int out_node,
                                         const Vector6& dout, const std::vector<double>& freqs, ResponseKind kind) {
  return frequency_response(modes, modes.node_rows(in_node), din, modes.node_rows(out_node), dout, freqs, kind);
}

}  // namespace pdamp::fem
