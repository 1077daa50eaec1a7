#include "fft_grid.hpp"

#include <fftw3.h>

#include <algorithm>

#include "kin/error.hpp"

namespace kin {

// Each resource freed by its own destructor: a plan that cannot be made leaves no buffer behind.
struct FftGrid::Fftw {
  struct Free {
    void operator()(void* p) const { fftw_free(p); }
  };
  std::unique_ptr<double, Free> real;
  std::unique_ptr<fftw_complex, Free> spectrum;
  fftw_plan forward = nullptr, backward = nullptr;
  ~Fftw() {
    if (forward) fftw_destroy_plan(forward);
    if (backward) fftw_destroy_plan(backward);
  }
};

FftGrid::FftGrid(int dim, const int (&n)[3]) : fftw_(std::make_unique<Fftw>()) {
  real_size_ = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  complex_size_ =
      static_cast<std::size_t>(n[2]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[0] / 2 + 1);
  fftw_->real.reset(fftw_alloc_real(real_size_));
  fftw_->spectrum.reset(fftw_alloc_complex(complex_size_));
  if (!fftw_->real || !fftw_->spectrum) throw Error("out of memory for the correlation map");
  double* real = fftw_->real.get();
  fftw_complex* spectrum = fftw_->spectrum.get();
  if (dim == 3) {
    fftw_->forward = fftw_plan_dft_r2c_3d(n[2], n[1], n[0], real, spectrum, FFTW_ESTIMATE);
    fftw_->backward = fftw_plan_dft_c2r_3d(n[2], n[1], n[0], spectrum, real, FFTW_ESTIMATE);
  } else {
    fftw_->forward = fftw_plan_dft_r2c_2d(n[1], n[0], real, spectrum, FFTW_ESTIMATE);
    fftw_->backward = fftw_plan_dft_c2r_2d(n[1], n[0], spectrum, real, FFTW_ESTIMATE);
  }
  if (!fftw_->forward || !fftw_->backward) throw Error("FFTW could not plan the correlation map's transforms");
}

FftGrid::~FftGrid() = default;

std::vector<std::complex<double>> FftGrid::transform(const std::vector<double>& in) {
  std::copy(in.begin(), in.end(), fftw_->real.get());
  fftw_execute(fftw_->forward);
  const fftw_complex* spectrum = fftw_->spectrum.get();
  std::vector<std::complex<double>> out(complex_size_);
  for (std::size_t k = 0; k < complex_size_; ++k) out[k] = {spectrum[k][0], spectrum[k][1]};
  return out;
}

std::vector<double> FftGrid::inverse(const std::vector<std::complex<double>>& in) {
  fftw_complex* spectrum = fftw_->spectrum.get();
  for (std::size_t k = 0; k < complex_size_; ++k) {
    spectrum[k][0] = in[k].real();
    spectrum[k][1] = in[k].imag();
  }
  fftw_execute(fftw_->backward);  // unnormalised: n times the inverse
  const double* real = fftw_->real.get();
  std::vector<double> out(real, real + real_size_);
  for (double& x : out) x /= static_cast<double>(real_size_);
  return out;
}

}  // namespace kin
