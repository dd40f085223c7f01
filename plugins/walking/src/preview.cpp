#include "stride/walking/preview.hpp"

#include "stride/walking/point_mass.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stride::walking {
namespace {

Eigen::Matrix2d rotation(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

/// out.leftCols(n) = U Za for the condensed dynamics U (3N × N, block lower triangular: the CoM state of
/// sample k depends on the CoP samples up to k) and one axis of the world CoP rows Za (N × n, mostly zero: a
/// sample's row has its own CoP offset and the footsteps before it). A dense product costs 3N² n
/// multiply-adds (30 000 at N = 16), this one 3N/2 per nonzero of Za on average.
template <class Rows>
void condensedTimesCopRows(const Eigen::MatrixXd& U, const Rows& Za, int n, Eigen::MatrixXd& out) {
  const int N = static_cast<int>(U.cols());
  out.leftCols(n).setZero();
  for (int i = 0; i < N; ++i) {
    const auto Ui = U.col(i).segment(3 * i, 3 * (N - i));
    for (int c = 0; c < n; ++c) {
      const double v = Za(i, c);
      if (v != 0.0) out.col(c).segment(3 * i, 3 * (N - i)) += v * Ui;
    }
  }
}

}  // namespace

PointMassPreview::PointMassPreview(int samples, PreviewParameters parameters)
    : N_(samples), p_(parameters) {
  if (N_ < 1) throw std::invalid_argument("PointMassPreview: samples must be ≥ 1, got " + std::to_string(N_));
  if (p_.max_steps < 1 || p_.max_steps > 8)
    throw std::invalid_argument("PointMassPreview: parameter 'max_steps' must be in [1, 8], got " +
                                std::to_string(p_.max_steps));
  const int nmax = 2 + 2 * N_ + 2 * p_.max_steps;
  T_.setZero(N_);
  external_shift_.setZero(N_, 2);
  S_.setZero(3 * N_, 3);
  U_.setZero(3 * N_, N_);
  step_A_.setZero(2 * (p_.max_steps + 1), nmax);
  step_b_.setZero(2 * (p_.max_steps + 1));
  yaw_.setZero(p_.max_steps + 1);
  cop_world_.reserve(2 * N_, nmax);
  current_cop_.reserve(2, nmax);
  com_states_.reserve(6 * N_, nmax);
  capturability_.reserve(2, nmax);
  cop_centering_.reserve(2 * N_, nmax);
  cop_velocity_.reserve(2 * N_, nmax);
  tmp_.setZero(3 * N_, nmax);
  tmp_b_.setZero(3 * N_);
  lb_.setZero(nmax);
  ub_.setZero(nmax);
  phase_.assign(N_, Phase::Single);
}

void PointMassPreview::externalShift(const PreviewInput& in, double w2) {
  double t = 0.0;
  for (int k = 0; k < N_; ++k) {
    t += T_(k);
    const double decay = std::isinf(in.external_decay) ? 1.0 : std::exp(-t / in.external_decay);
    external_shift_.row(k) = (decay / w2) * in.external_acceleration.transpose();
  }
}

AffineRows PointMassPreview::footstepWorld(int j) const {
  if (j < 0 || j > K_)
    throw std::invalid_argument("PointMassPreview::footstepWorld: footstep " + std::to_string(j) +
                                " outside 0.." + std::to_string(K_));
  AffineRows r;
  r.A = step_A_.block(2 * j, 0, 2, variables());
  r.b = step_b_.segment<2>(2 * j);
  r.rows = 2;
  r.cols = variables();
  return r;
}

void PointMassPreview::update(const PreviewHorizon& h, const PreviewInput& in) {
  if (static_cast<int>(h.samples.size()) != N_)
    throw std::invalid_argument("PointMassPreview::update: horizon has " +
                                std::to_string(h.samples.size()) + " samples, expected " +
                                std::to_string(N_));
  if (h.steps > p_.max_steps)
    throw std::invalid_argument("PointMassPreview::update: horizon has K = " + std::to_string(h.steps) +
                                " footsteps, more than parameter 'max_steps' = " +
                                std::to_string(p_.max_steps));
  if (in.step_yaw.size() != 0 && in.step_yaw.size() < h.steps)
    throw std::invalid_argument("PointMassPreview::update: input 'step_yaw' has " +
                                std::to_string(in.step_yaw.size()) + " entries, expected K = " +
                                std::to_string(h.steps) + " (or none)");
  if (!in.external_acceleration.allFinite() || !(in.external_decay > 0.0))
    throw std::invalid_argument("PointMassPreview::update: input 'external_acceleration' must be finite and "
                                "'external_decay' > 0 (inf = held)");
  omega_ = pendulumFrequency(p_.gravity, in.com_height);
  K_ = h.steps;
  const int n = variables();
  const double w2 = omega_ * omega_;

  // Footstep frames: p_j = p_{j-1} + R_{j-1} Δp̂_j (affine in v), R_j from the given headings.
  yaw_(0) = in.support_yaw;
  for (int j = 1; j <= K_; ++j) yaw_(j) = in.step_yaw.size() ? in.step_yaw(j - 1) : in.support_yaw;
  step_A_.leftCols(n).setZero();
  step_b_.segment<2>(0) = in.support_position;
  for (int j = 1; j <= K_; ++j) {
    step_A_.block(2 * j, 0, 2, n) = step_A_.block(2 * (j - 1), 0, 2, n);
    step_A_.block<2, 2>(2 * j, stepColumn(j)) += rotation(yaw_(j - 1));
    step_b_.segment<2>(2 * j) = step_b_.segment<2>(2 * (j - 1));
  }

  // World CoP: z_k = p_{σ_k} + R_{σ_k} ẑ_k.
  cop_world_.rows = 2 * N_;
  cop_world_.cols = n;
  cop_world_.matrix().setZero();
  for (int k = 1; k <= N_; ++k) {
    const PreviewSample& s = h.samples[k - 1];
    const int j = s.step_var + 1;  // 0 = current support
    T_(k - 1) = s.interval;
    phase_[k - 1] = s.phase;
    cop_world_.A.block(2 * (k - 1), 0, 2, n) = step_A_.block(2 * j, 0, 2, n);
    cop_world_.A.block<2, 2>(2 * (k - 1), copColumn(k)) += rotation(yaw_(j));
    cop_world_.b.segment<2>(2 * (k - 1)) = step_b_.segment<2>(2 * j);
    if (s.blend > 1e-9 && j + 1 <= K_) {
      // Sliding frame: p_j + w (p_{j+1} − p_j); the CoP offset stays in footstep j's orientation.
      cop_world_.A.block(2 * (k - 1), 0, 2, n) += s.blend * (step_A_.block(2 * (j + 1), 0, 2, n) - step_A_.block(2 * j, 0, 2, n));
      cop_world_.b.segment<2>(2 * (k - 1)) += s.blend * (step_b_.segment<2>(2 * (j + 1)) - step_b_.segment<2>(2 * j));
    }
  }

  // CoM states: per axis x_k = S_k (c₀, ċ₀, c̈₀ + a₀) + Σ_i U_{k,i} (z_i − a_i/ω²).
  condensePreview(T_, omega_, S_, U_);
  const bool pushed = !in.external_acceleration.isZero();
  if (pushed) externalShift(in, w2);
  com_states_.rows = 6 * N_;
  com_states_.cols = n;
  using RowsOfAxis = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::Stride<Eigen::Dynamic, 2>>;
  using VecOfAxis = Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>>;
  for (int a = 0; a < 2; ++a) {
    const RowsOfAxis Za(cop_world_.A.data() + a, N_, n,
                        Eigen::Stride<Eigen::Dynamic, 2>(cop_world_.A.rows(), 2));
    const VecOfAxis za(cop_world_.b.data() + a, N_);
    condensedTimesCopRows(U_, Za, n, tmp_);
    tmp_b_.noalias() = U_ * za;
    const double a0 = in.external_acceleration(a);
    if (pushed) tmp_b_.noalias() -= U_ * external_shift_.col(a);  // the model's CoP z − a/ω²
    const Eigen::Vector3d x0(in.com_position(a), in.com_velocity(a), a0);
    for (int k = 0; k < N_; ++k) {
      auto rows = com_states_.A.block(6 * k + 3 * a, 0, 3, n);
      rows = tmp_.block(3 * k, 0, 3, n);
      rows.col(accelerationColumn() + a) += S_.block<3, 1>(3 * k, 2);
      com_states_.b.segment<3>(6 * k + 3 * a) = tmp_b_.segment<3>(3 * k) + S_.middleRows<3>(3 * k) * x0;
    }
  }

  // Terminal capturability (eq. 14): ċ_N + c̈_N / ω = 0 per axis.
  capturability_.rows = 2;
  capturability_.cols = n;
  for (int a = 0; a < 2; ++a) {
    const int r = 6 * (N_ - 1) + 3 * a;
    capturability_.A.row(a).head(n) = com_states_.A.row(r + 1).head(n) + com_states_.A.row(r + 2).head(n) / omega_;
    capturability_.b(a) = com_states_.b(r + 1) + com_states_.b(r + 2) / omega_;
  }

  // CoP centering (eq. 21): in the support frame the footstep term of Z − V P vanishes; ẑ_k → sole centre.
  cop_centering_.rows = 2 * N_;
  cop_centering_.cols = n;
  cop_centering_.matrix().setZero();
  for (int k = 1; k <= N_; ++k) {
    const PreviewSample& s = h.samples[k - 1];
    cop_centering_.A.block<2, 2>(2 * (k - 1), copColumn(k)).setIdentity();
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    if (s.phase != Phase::InitialDouble) {
      const Foot f = s.step_var < 0 ? h.now.support_foot : h.step_foot[s.step_var];
      centre = p_.sole_center;
      if (f == Foot::Right) centre.y() = -centre.y();
    }
    cop_centering_.b.segment<2>(2 * (k - 1)) = -centre;
  }

  // CoP velocity (eq. 22): (z_k − z_{k−1}) / T_k, world frame; z₀ = c₀ − c̈₀/ω².
  cop_velocity_.rows = 2 * N_;
  cop_velocity_.cols = n;
  for (int k = 1; k <= N_; ++k) {
    auto rows = cop_velocity_.A.block(2 * (k - 1), 0, 2, n);
    rows = cop_world_.A.block(2 * (k - 1), 0, 2, n);
    Eigen::Vector2d b = cop_world_.b.segment<2>(2 * (k - 1));
    if (k == 1) {
      rows.block<2, 2>(0, accelerationColumn()) += Eigen::Matrix2d::Identity() / w2;
      b -= in.com_position;
    } else {
      rows -= cop_world_.A.block(2 * (k - 2), 0, 2, n);
      b -= cop_world_.b.segment<2>(2 * (k - 2));
    }
    rows /= T_(k - 1);
    cop_velocity_.b.segment<2>(2 * (k - 1)) = b / T_(k - 1);
  }

  // Current CoP ẑ₀ = R₀ᵀ(c₀ − c̈₀/ω² − p₀) and its box.
  {
    const Eigen::Matrix2d R0t = rotation(in.support_yaw).transpose();
    current_cop_.rows = 2;
    current_cop_.cols = n;
    current_cop_.matrix().setZero();
    current_cop_.A.block<2, 2>(0, accelerationColumn()) = -R0t / w2;
    current_cop_.b.head<2>() = R0t * (in.com_position - in.support_position);
    const CopBounds& cb = p_.cop;
    if (h.now.phase == Phase::InitialDouble) {
      current_ub_ = Eigen::Vector2d(cb.double_half_length, cb.double_half_width);
      current_lb_ = -current_ub_;
    } else {
      current_ub_ = Eigen::Vector2d(cb.single_half_length, cb.single_half_width);
      current_lb_ = -current_ub_;
      if (h.now.phase == Phase::Double) {
        const Eigen::Matrix2d Rp = rotation(in.previous_support_yaw);
        for (int corner = 0; corner < 4; ++corner) {
          const Eigen::Vector2d local((corner & 1 ? 1.0 : -1.0) * cb.single_half_length,
                                      (corner & 2 ? 1.0 : -1.0) * cb.single_half_width);
          const Eigen::Vector2d q = R0t * (in.previous_support_position + Rp * local - in.support_position);
          current_lb_ = current_lb_.cwiseMin(q);
          current_ub_ = current_ub_.cwiseMax(q);
        }
      }
    }
  }

  // Simple bounds (eq. 11, 12).
  const double inf = std::numeric_limits<double>::infinity();
  lb_.head<2>().setConstant(-inf);
  ub_.head<2>().setConstant(inf);
  for (int k = 1; k <= N_; ++k) {
    const bool ds = phase_[k - 1] == Phase::InitialDouble;
    const double hx = ds ? p_.cop.double_half_length : p_.cop.single_half_length;
    const double hy = ds ? p_.cop.double_half_width : p_.cop.single_half_width;
    lb_.segment<2>(copColumn(k)) = Eigen::Vector2d(-hx, -hy);
    ub_.segment<2>(copColumn(k)) = Eigen::Vector2d(hx, hy);
  }
  const FootstepBounds& fb = p_.footsteps;
  for (int j = 1; j <= K_; ++j) {
    const int c = stepColumn(j);
    if (h.step_on_ground[j - 1]) {
      lb_.segment<2>(c) = ub_.segment<2>(c) = in.first_step_on_ground;
    } else if (j == 1 && in.freeze_next_step) {
      lb_.segment<2>(c) = ub_.segment<2>(c) = in.frozen_next_step;
    } else {
      const bool left = h.step_foot[j - 1] == Foot::Left;
      lb_.segment<2>(c) = Eigen::Vector2d(fb.x_min, left ? fb.lateral_min : -fb.lateral_max);
      ub_.segment<2>(c) = Eigen::Vector2d(fb.x_max, left ? fb.lateral_max : -fb.lateral_min);
    }
  }
}

void previewGuess(const PointMassPreview& prev, const PreviewHorizon& ph,
                  const Eigen::Ref<const Eigen::VectorXd>& x, double prev_time, const PointMassPreview& now,
                  const PreviewHorizon& nh, Eigen::Ref<Eigen::VectorXd> guess) {
  const int n = now.variables(), N = now.samples();
  if (guess.size() != n || x.size() != prev.variables() || prev.samples() != N)
    throw std::invalid_argument("previewGuess: sizes do not match the previews (guess " +
                                std::to_string(guess.size()) + ", expected " + std::to_string(n) +
                                "; previous solution " + std::to_string(x.size()) + ", expected " +
                                std::to_string(prev.variables()) + ")");
  guess.setZero();
  guess.head<2>() = x.head<2>();
  const auto lb = now.lowerBounds();
  const auto ub = now.upperBounds();
  // Footsteps: world positions of the previous solution, matched by absolute index.
  const int prev_first = ph.now.support_step, prev_last = prev_first + prev.steps();
  Eigen::Vector2d p_prev_frame = now.footstepOffset(0);  // p_{j-1} of the new chain, starting at p₀
  for (int j = 1; j <= now.steps(); ++j) {
    const int a = nh.now.support_step + j;
    const int c = now.stepColumn(j);
    Eigen::Vector2d d;
    if (a >= prev_first && a <= prev_last) {
      const int jp = a - prev_first;
      const Eigen::Vector2d pa = prev.footstepMatrix(jp) * x + prev.footstepOffset(jp);
      d = rotation(now.stepYaw(j - 1)).transpose() * (pa - p_prev_frame);
    } else if (j >= 3) {
      d = guess.segment<2>(now.stepColumn(j - 2));
    } else {
      d = 0.5 * (lb.segment<2>(c) + ub.segment<2>(c));
    }
    d = d.cwiseMax(lb.segment<2>(c)).cwiseMin(ub.segment<2>(c));
    guess.segment<2>(c) = d;
    p_prev_frame += rotation(now.stepYaw(j - 1)) * d;
  }
  // CoP: previous world trajectory at the new sample instants, in the new support frames.
  const Eigen::Vector2d z0 = prev.footstepOffset(0) +
                             rotation(prev.stepYaw(0)) * (prev.currentCop().A.block<2, Eigen::Dynamic>(0, 0, 2, prev.variables()) * x +
                                                          prev.currentCop().b.head<2>());
  const auto& Zp = prev.copWorld();
  auto worldAt = [&](double t) -> Eigen::Vector2d {
    double t0 = prev_time;
    Eigen::Vector2d zA = z0;
    for (int k = 0; k < N; ++k) {
      const double t1 = ph.samples[k].time;
      const Eigen::Vector2d zB = Zp.A.block<2, Eigen::Dynamic>(2 * k, 0, 2, Zp.cols) * x + Zp.b.segment<2>(2 * k);
      if (t <= t1) {
        const double s = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
        return zA + s * (zB - zA);
      }
      t0 = t1;
      zA = zB;
    }
    return zA;
  };
  for (int k = 1; k <= N; ++k) {
    const PreviewSample& s = nh.samples[k - 1];
    const int j = s.step_var + 1;
    Eigen::Vector2d pj = now.footstepOffset(j) + now.footstepMatrix(j) * guess;
    const Eigen::Vector2d zhat = rotation(now.stepYaw(j)).transpose() * (worldAt(s.time) - pj);
    const int c = PointMassPreview::copColumn(k);
    guess.segment<2>(c) = zhat.cwiseMax(lb.segment<2>(c)).cwiseMin(ub.segment<2>(c));
  }
}

}  // namespace stride::walking
