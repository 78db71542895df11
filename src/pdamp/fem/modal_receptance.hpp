#pragma once
// The receptance of one mass-normalised mode, the building block of every linear frequency
// response in pdamp (the baseline FRF, the linear steady state a frequency point starts from,
// the cavity speed bound):
//   q'' + 2 zeta_k omega_k q' + omega_k^2 q = Q e^{i omega t}   =>   q = G_k(omega) Q e^{i omega t},
//   G_k(omega) = 1 / (omega_k^2 - omega^2 + 2 i zeta_k omega_k omega)      (m/N per unit modal load)
// A rigid-body mode (omega_k = 0) has no bounded static response; callers decide what that means.
#include <complex>

namespace pdamp::fem {

inline std::complex<double> modal_receptance(double omega_k, double zeta_k, double omega) {
  return 1.0 / std::complex<double>(omega_k * omega_k - omega * omega, 2.0 * zeta_k * omega_k * omega);
}

}  // namespace pdamp::fem
