// Rapidly exponentially stabilizing CLF on the output coordinates eta = (y, ydot) of a relative-degree-2
// system yddot = mu (Ames, Galloway, Sreenath, Grizzle, IEEE TAC 2014):
// F = [0 I; 0 0], G = [0; I], P_eps = diag(I/eps, I) P diag(I/eps, I), V = eta' P_eps eta,
// required rate (c3/eps) V, c3 = lambda_min(Q) / lambda_max(P). Default P from the Lyapunov equation
// of PD gains, A' P + P A = -Q with A = [0 I; -Kp I, -Kd I]; the CARE F' P + P F - P G G' P + Q = 0 is an option.
// The defaults (Kp 1, Kd 1.8, Q = I, eps 0.07: c3 0.596, rate 8.51 1/s) are the values of public RABBIT code;
// with the CARE's P (Q = R = I: c3 0.366) law (a) falls within 4 steps even on the nominal plant (measured in
// this project).
#pragma once

#include <Eigen/Eigenvalues>

#include "minnorm/clf/pd_lyapunov_clf.hpp"
#include "minnorm/clf/riccati.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

enum class ResClfPSource { lyapunov_pd, care };

struct ResClfConfig {
  double eps = 0.07;  // public RABBIT code's value: a larger eps falls sooner (measured in this project)
  double kp = 1.0, kd = 1.8;
  double q_scale = 1.0;  // Q = q_scale I (public RABBIT code: Q = I)
  ResClfPSource p_source = ResClfPSource::lyapunov_pd;
};

// NY outputs, eta of size 2 NY.
template <int NY>
class ResClf {
 public:
  static constexpr int NE = 2 * NY;
  using EtaVec = Vector<NE>;
  using EtaMat = Matrix<NE, NE>;

  explicit ResClf(const ResClfConfig& c = {}) : config_(c) {
    MINNORM_REQUIRE(c.eps > 0.0, "ResClf: eps is ", c.eps, ", expected > 0");
    MINNORM_REQUIRE(c.q_scale > 0.0, "ResClf: q_scale is ", c.q_scale, ", expected > 0");
    const MatrixX I = MatrixX::Identity(NY, NY), Z = MatrixX::Zero(NY, NY);
    const MatrixX Q = c.q_scale * MatrixX::Identity(NE, NE);
    MatrixX P;
    if (c.p_source == ResClfPSource::lyapunov_pd) {
      MINNORM_REQUIRE(c.kp > 0.0 && c.kd > 0.0, "ResClf: PD gains kp = ", c.kp, ", kd = ", c.kd,
                      " must be positive (A Hurwitz)");
      P = solve_lyapunov(pd_closed_loop<NY>(Vector<NY>::Constant(c.kp), Vector<NY>::Constant(c.kd)), Q);
    } else {
      MatrixX F(NE, NE), G(NE, NY);
      F << Z, I, Z, Z;
      G << Z, I;
      P = solve_care(F, G, Q, MatrixX::Identity(NY, NY));
    }
    P_ = P;
    Eigen::SelfAdjointEigenSolver<EtaMat> es(P_);
    MINNORM_REQUIRE(es.eigenvalues().minCoeff() > 0.0, "ResClf: P is not positive definite (lambda_min ",
                    es.eigenvalues().minCoeff(), ")");
    c3_ = c.q_scale / es.eigenvalues().maxCoeff();
    EtaVec scale;
    scale.template head<NY>().setConstant(1.0 / c.eps);
    scale.template tail<NY>().setOnes();
    P_eps_ = scale.asDiagonal() * P_ * scale.asDiagonal();
    // F' P_eps + P_eps F, the drift part of Vdot at mu = 0.
    EtaMat F = EtaMat::Zero();
    F.template topRightCorner<NY, NY>().setIdentity();
    FtP_PF_ = F.transpose() * P_eps_ + P_eps_ * F;
  }

  const ResClfConfig& config() const { return config_; }
  const EtaMat& P() const { return P_; }
  const EtaMat& P_eps() const { return P_eps_; }
  double c3() const { return c3_; }
  double rate_constant() const { return c3_ / config_.eps; }  // (c3 / eps), 1/s

  double value(const EtaVec& eta) const { return eta.dot(P_eps_ * eta); }
  Matrix<1, NE> gradient(const EtaVec& eta) const { return 2.0 * (P_eps_ * eta).transpose(); }
  double rate(const EtaVec& eta) const { return rate_constant() * value(eta); }  // required decrease

  // Vdot = lf_v + lg_v mu for yddot = mu: the derivative along eta' = F eta + G mu.
  struct LieMu {
    double lf_v;
    Matrix<1, NY> lg_v;
  };
  LieMu lie_mu(const EtaVec& eta) const {
    return {eta.dot(FtP_PF_ * eta), 2.0 * (P_eps_ * eta).template tail<NY>().transpose()};
  }

  // Through the feedback linearization yddot = lf2y + lglfy u: Vdot = L_f V + L_g V u.
  template <int NU>
  struct LieU {
    double lf_v;
    Matrix<1, NU> lg_v;
  };
  template <int NU>
  LieU<NU> lie_u(const EtaVec& eta, const Vector<NY>& lf2y, const Matrix<NY, NU>& lglfy) const {
    const LieMu l = lie_mu(eta);
    return {l.lf_v + l.lg_v.dot(lf2y.transpose()), l.lg_v * lglfy};
  }

 private:
  ResClfConfig config_;
  EtaMat P_, P_eps_, FtP_PF_;
  double c3_ = 0.0;
};

}  // namespace minnorm
