#pragma once
// FFTW plans and buffers for one grid of n[0] x n[1] (x n[2]) cells, owned: made once per map,
// freed with it (FFTW_ESTIMATE: the same algorithm every run, so the same bits). Row-major
// [k][j][i]: k along c, j along b, i along a. Not to be shared between threads.
#include <complex>
#include <cstddef>
#include <memory>
#include <vector>

namespace kin {

class FftGrid {
 public:
  // Throws kin::Error when the buffers cannot be had.
  FftGrid(int dim, const int (&cells)[3]);
  ~FftGrid();
  FftGrid(const FftGrid&) = delete;
  FftGrid& operator=(const FftGrid&) = delete;

  std::size_t real_size() const { return real_size_; }
  // The forward transform of a real field (real_size() values) and the inverse of a spectrum,
  // normalised (the inverse of the forward gives the field back).
  std::vector<std::complex<double>> transform(const std::vector<double>& in);
  std::vector<double> inverse(const std::vector<std::complex<double>>& in);

 private:
  struct Fftw;  // the plans and FFTW's buffers (fftw3.h stays out of this header)
  std::size_t real_size_, complex_size_;
  std::unique_ptr<Fftw> fftw_;
};

}  // namespace kin
