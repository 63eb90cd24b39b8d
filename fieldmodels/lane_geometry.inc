// The per-lane geometry of the field kernels, included inside an anonymous namespace of
// magsim::field_kernel by column_sweep_baseline.cpp, column_sweep_avx2.cpp (fieldmodels/column_sweep.inc)
// and spherical_harmonic.cpp (the single-point sweep), so that each unit has its own internal copy,
// compiled for its instruction set. Needs <cmath> included before.

// Per-lane geometry: θ, φ as cosines/sines (no trig calls), x/r = sin θ cos φ, y/r = sin θ sin φ, a/r.
template <int W>
inline void SetUpGeometry(const double* x, const double* y, const double* z, LaneField<W>& out, double* xr,
                          double* yr, double* ar) {
  constexpr double a = kGeomagneticReferenceRadius_m;
  for (int l = 0; l < W; ++l) {
    const double rho2 = x[l] * x[l] + y[l] * y[l];
    const double r = std::sqrt(rho2 + z[l] * z[l]);
    const double rho = std::sqrt(rho2);
    const double inv_r = 1.0 / r;
    const bool off_axis = rho > 0.0;
    const double inv_rho = off_axis ? 1.0 / rho : 0.0;
    out.cos_theta[l] = z[l] * inv_r;
    out.sin_theta[l] = rho * inv_r;
    out.cos_phi[l] = off_axis ? x[l] * inv_rho : 1.0;  // on the axis: the basis of longitude 0
    out.sin_phi[l] = y[l] * inv_rho;
    xr[l] = x[l] * inv_r;
    yr[l] = y[l] * inv_r;
    ar[l] = a * inv_r;
  }
}

