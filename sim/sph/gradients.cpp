// See gradients.hpp. One gather loop over each neighbour list; vectorises.
#include "sph/gradients.hpp"

#include "sph/kernels.hpp"

namespace blast::sph {

template <class Kernel>
void compute_gradients(ParticleArrays& p, const NeighbourList& list) {
  const long count = static_cast<long>(list.owners());
  const std::uint32_t* index = list.index.data();
  const double *x = p.x.data(), *y = p.y.data(), *m = p.mass.data(), *rho = p.density.data();
  const double *pr = p.pressure.data(), *vx = p.vx.data(), *vy = p.vy.data();
  // Dynamic chunks, as the pilot density's loop (density.cpp): the same bits either way.
#pragma omp parallel for schedule(dynamic, 128) if (count >= kParallelPairLoops)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const double xi = x[i], yi = y[i], inv_h = 1.0 / p.h[i];
    const double rho_i = rho[i], p_i = pr[i], vx_i = vx[i], vy_i = vy[i];
    double rx = 0.0, ry = 0.0, px = 0.0, py = 0.0;
    double uxx = 0.0, uxy = 0.0, uyx = 0.0, uyy = 0.0, div = 0.0;
    const std::uint32_t* neighbours = index + list.offset[i];
    const std::size_t count_i = list.offset[i + 1] - list.offset[i];
#pragma omp simd reduction(+ : rx, ry, px, py, uxx, uxy, uyx, uyy, div)
    for (std::size_t n = 0; n < count_i; ++n) {
      const std::uint32_t j = neighbours[n];
      const double dx = xi - x[j], dy = yi - y[j];  // x_ij
      const double f = Kernel::eval(dx * dx + dy * dy, inv_h).f;
      const double gx = dx * f, gy = dy * f;  // grad_i W(r_ij, h_i)
      const double volume = m[j] / rho[j];
      const double d_rho = volume * (rho[j] - rho_i), d_p = volume * (pr[j] - p_i);
      const double d_vx = volume * (vx[j] - vx_i), d_vy = volume * (vy[j] - vy_i);
      rx += d_rho * gx, ry += d_rho * gy;
      px += d_p * gx, py += d_p * gy;
      uxx += d_vx * gx, uxy += d_vx * gy;
      uyx += d_vy * gx, uyy += d_vy * gy;
      div += m[j] * ((vx_i - vx[j]) * gx + (vy_i - vy[j]) * gy);
    }
    p.grad_rho_x[i] = rx, p.grad_rho_y[i] = ry;
    p.grad_p_x[i] = px, p.grad_p_y[i] = py;
    p.grad_vx_x[i] = uxx, p.grad_vx_y[i] = uxy;
    p.grad_vy_x[i] = uyx, p.grad_vy_y[i] = uyy;
    p.div_v[i] = -div / rho_i;
  }
}

template void compute_gradients<GaussianKernel>(ParticleArrays&, const NeighbourList&);
template void compute_gradients<CubicSplineKernel>(ParticleArrays&, const NeighbourList&);

}  // namespace blast::sph
