#include "leg_odometry_ekf.h"

#include <cmath>

#include "skate/math/so3.h"

namespace skate::plugins::ekf {

// Error state: [δp δv δθ δb_a δb_g δp_1 … δp_n], orientation error on the right (body frame):
// R = R̂ Exp(δθ).
namespace {
constexpr int kP = 0, kV = 3, kTheta = 6, kBa = 9, kBg = 12;

// P ← P − K Lᵀ for n×m K and L (the covariance update K H P with H P = Lᵀ): each column of P
// less a combination of K's m columns, two columns a pass (Eigen's general products of these
// dynamic-size blocks cost more to set up than they compute). The whole matrix, though K Lᵀ is
// symmetric: updating half and mirroring measured no faster at -O3.
template <int M>
void SubtractOuter(const Eigen::Matrix<double, Eigen::Dynamic, M, 0, kMaxState, M>& K,
                   const Eigen::Matrix<double, Eigen::Dynamic, M, 0, kMaxState, M>& L,
                   LegOdometryEkf::StateCov* P) {
  static_assert(M == 1 || M == 3);
  const int n = static_cast<int>(P->rows());
  const double* k = K.data();  // column-major, n rows
  double* p = P->data();       // column-major, n rows (the outer stride of this storage)
  // Two columns of P a pass, so each of K's coefficients is loaded once for both.
  int j = 0;
  for (; j + 1 < n; j += 2) {
    double* p0 = p + static_cast<std::ptrdiff_t>(j) * n;
    double* p1 = p0 + n;
    double a0[M], a1[M];
    for (int c = 0; c < M; ++c) {
      a0[c] = L(j, c);
      a1[c] = L(j + 1, c);
    }
    for (int i = 0; i < n; ++i) {
      double s0 = 0.0, s1 = 0.0;
      for (int c = 0; c < M; ++c) {
        s0 += k[i + c * n] * a0[c];
        s1 += k[i + c * n] * a1[c];
      }
      p0[i] -= s0;
      p1[i] -= s1;
    }
  }
  for (; j < n; ++j) {
    double* p0 = p + static_cast<std::ptrdiff_t>(j) * n;
    for (int i = 0; i < n; ++i) {
      double s0 = 0.0;
      for (int c = 0; c < M; ++c) s0 += k[i + c * n] * L(j, c);
      p0[i] -= s0;
    }
  }
}

}  // namespace

void LegOdometryEkf::Configure(int num_legs, const EkfNoise& noise, const Eigen::Vector3d& g_I) {
  num_legs_ = num_legs;
  n_ = 15 + 3 * num_legs;
  noise_ = noise;
  g_I_ = g_I;
  P_.setZero(n_, n_);
  left_.setZero(n_, 6);
  Reset(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), nullptr);
}

void LegOdometryEkf::Reset(const Eigen::Vector3d& p_IB_I, const Eigen::Quaterniond& q_IB,
                           const Eigen::Vector3d* p_IWi_I) {
  p_ = p_IB_I;
  v_.setZero();
  R_ = q_IB.normalized().toRotationMatrix();
  b_a_.setZero();
  b_g_.setZero();
  for (int i = 0; i < num_legs_; ++i) feet_[i] = p_IWi_I ? p_IWi_I[i] : p_IB_I;
  P_.setZero();
  P_.diagonal().segment<3>(kP).setConstant(1e-4);
  P_.diagonal().segment<3>(kV).setConstant(1e-2);
  // Roll and pitch as the AHRS gives them; the yaw is the estimate's own start (its world frame's
  // heading is defined by it), so it starts known.
  P_.diagonal().segment<2>(kTheta).setConstant(1e-4);  // 0.6°: the AHRS class is 0.2-0.3°
  P_(kTheta + 2, kTheta + 2) = 1e-8;
  P_.diagonal().segment<3>(kBa).setConstant(1e-2);
  P_.diagonal().segment<3>(kBg).setConstant(1e-4);
  for (int i = 0; i < num_legs_; ++i) P_.diagonal().segment<3>(Foot(i)).setConstant(1e-4);
}

void LegOdometryEkf::Predict(const Eigen::Vector3d& f_meas_B, const Eigen::Vector3d& w_meas_B,
                             double dt, const bool* in_contact, const Eigen::Vector3d* glide_I) {
  const Eigen::Vector3d f_B = f_meas_B - b_a_;
  const Eigen::Vector3d w_B = w_meas_B - b_g_;
  const Eigen::Vector3d a_I = R_ * f_B + g_I_;
  const Eigen::Vector3d w_I = R_ * w_B;
  // F = I except the rows of δp, δv, δθ and of the gliding feet (linearised at the prior):
  //   δp' = δp + dt δv
  //   δv' = δv - R [f]× dt δθ - R dt δb_a
  //   δθ' = Exp(-ω dt) δθ - dt δb_g
  //   δp_i' = δp_i + dt s sᵀ δv + dt ((sᵀu)(n × s) + ((n × s)ᵀu) s) nᵀ R δθ   (gliding, below)
  const Eigen::Matrix3d A_vtheta = -R_ * Skew(f_B) * dt;
  const Eigen::Matrix3d A_vba = -R_ * dt;
  const Eigen::Matrix3d A_thetatheta = RotationExp(-w_B * dt);
  // A gliding contact moves along its glide s with the torso's velocity there, u = v + ω_n × r
  // (ω_n the yaw rate; the legs' own motion is its process noise): the glide is the skate's, so the
  // contact's motion across it is what leg odometry sees. s is the torso's heading on the ground: a
  // heading error δψ (the rotation R δθ about the vertical n) turns it by δψ about n, moving the
  // predicted contact across the true glide — the heading's error becomes felt by the contacts,
  // and the filter stays consistent while it glides:
  //   δs = (n × s) nᵀ R δθ,  δ(s sᵀ u) = ((sᵀu)(n × s) + ((n × s)ᵀu) s) nᵀ R δθ.
  const Eigen::Vector3d n_I = -g_I_.normalized();
  const Eigen::RowVector3d nR = n_I.transpose() * R_;
  int gliding = 0;
  for (int i = 0; i < num_legs_; ++i) {
    const Eigen::Vector3d& s_I = glide_I[i];
    if (!in_contact[i] || s_I.isZero()) continue;
    // Only the yaw rate moves the contacts with the torso: the legs take up its roll and pitch.
    const Eigen::Vector3d u_I = v_ + (w_I.dot(n_I) * n_I).cross(feet_[i] - p_);
    const double along = s_I.dot(u_I);
    feet_[i] += s_I * (along * dt);
    const Eigen::Vector3d m_I = n_I.cross(s_I);
    glide_rows_[gliding].leg = i;
    glide_rows_[gliding].F_v = s_I * s_I.transpose() * dt;
    glide_rows_[gliding].F_theta = (along * m_I + m_I.dot(u_I) * s_I) * nR * dt;
    ++gliding;
  }
  p_ += v_ * dt + 0.5 * a_I * dt * dt;
  v_ += a_I * dt;
  R_ = R_ * RotationExp(w_B * dt);
  // Keep R orthonormal against round-off.
  const Eigen::Quaterniond q(R_);
  R_ = q.normalized().toRotationMatrix();

  // P' = F P Fᵀ + Q, applying F's changed rows only (the rows of δp, δv, δθ and of each
  // gliding foot): first to P's rows (F P), then to its columns ((F P) Fᵀ), each pass down
  // contiguous columns, with no transposed copy: the rows' pass takes one column at a time
  // (its first 15 entries are all F's rows read), the columns' pass whole columns.
  for (int j = 0; j < n_; ++j) {  // F P
    auto P_j = P_.col(j);
    const Eigen::Matrix<double, 15, 1> t = P_j.head<15>();
    P_j.segment<3>(kP) = t.segment<3>(kP) + dt * t.segment<3>(kV);
    P_j.segment<3>(kV) =
        t.segment<3>(kV) + A_vtheta * t.segment<3>(kTheta) + A_vba * t.segment<3>(kBa);
    P_j.segment<3>(kTheta) = A_thetatheta * t.segment<3>(kTheta) - dt * t.segment<3>(kBg);
    for (int g = 0; g < gliding; ++g) {
      const GlideRows& r = glide_rows_[g];
      P_j.segment<3>(Foot(r.leg)) += r.F_v * t.segment<3>(kV) + r.F_theta * t.segment<3>(kTheta);
    }
  }
  // (F P) Fᵀ: the columns of δv and δθ are read after they change, so they are kept; the others
  // are read before (δp's, the feet's) or never change (the biases').
  left_.leftCols<3>() = P_.middleCols<3>(kV);
  left_.rightCols<3>() = P_.middleCols<3>(kTheta);
  const auto V = left_.leftCols<3>();
  const auto Theta = left_.rightCols<3>();
  for (int g = 0; g < gliding; ++g) {
    const GlideRows& r = glide_rows_[g];
    P_.middleCols<3>(Foot(r.leg)) +=
        V.lazyProduct(r.F_v.transpose()) + Theta.lazyProduct(r.F_theta.transpose());
  }
  P_.middleCols<3>(kP) += dt * V;
  P_.middleCols<3>(kV) = V + Theta.lazyProduct(A_vtheta.transpose()) +
                         P_.middleCols<3>(kBa).lazyProduct(A_vba.transpose());
  P_.middleCols<3>(kTheta) =
      Theta.lazyProduct(A_thetatheta.transpose()) - dt * P_.middleCols<3>(kBg);
  // Symmetric again (the round-off of the two passes): the lower triangle mirrored. Then Q,
  // which is block-diagonal.
  P_.triangularView<Eigen::StrictlyUpper>() = P_.transpose();
  P_.diagonal().segment<3>(kV).array() += noise_.accelerometer * noise_.accelerometer * dt;
  P_.diagonal().segment<3>(kTheta).array() += noise_.gyro * noise_.gyro * dt;
  P_.diagonal().segment<3>(kBa).array() +=
      noise_.accelerometer_bias * noise_.accelerometer_bias * dt;
  P_.diagonal().segment<3>(kBg).array() += noise_.gyro_bias * noise_.gyro_bias * dt;
  for (int i = 0; i < num_legs_; ++i) {
    if (!in_contact[i]) {
      P_.diagonal().segment<3>(Foot(i)).array() += noise_.foot_swing * noise_.foot_swing * dt;
    } else {
      const Eigen::Vector3d& s = glide_I[i];  // zero for a planted foot
      P_.block<3, 3>(Foot(i), Foot(i)).diagonal().array() +=
          noise_.foot_stance * noise_.foot_stance * dt;
      P_.block<3, 3>(Foot(i), Foot(i)) +=
          noise_.foot_glide * noise_.foot_glide * dt * s * s.transpose();
    }
  }
}

void LegOdometryEkf::UpdateContact(int leg, const Eigen::Vector3d& p_BWi_B) {
  const Eigen::Vector3d d_I = feet_[leg] - p_;
  const Eigen::Vector3d predicted_B = R_.transpose() * d_I;
  const Eigen::Vector3d residual = p_BWi_B - predicted_B;
  // H: ∂/∂δp = -Rᵀ, ∂/∂δθ = [Rᵀ d]×, ∂/∂δp_i = Rᵀ, zero elsewhere. The position's and the
  // foot's blocks are opposite: P Hᵀ = (P_i - P_p) R + P_θ H_θᵀ, one product fewer (n×3 by
  // 3×3: coefficient-wise products, see SubtractOuter).
  const Eigen::Matrix3d H_theta = Skew(predicted_B);
  const int f = Foot(leg);
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> PHt =
      (P_.middleCols<3>(f) - P_.middleCols<3>(kP)).lazyProduct(R_) +
      P_.middleCols<3>(kTheta).lazyProduct(H_theta.transpose());
  Eigen::Matrix3d S = R_.transpose() * (PHt.middleRows<3>(f) - PHt.middleRows<3>(kP)) +
                      H_theta * PHt.middleRows<3>(kTheta);
  S.diagonal().array() += noise_.kinematics * noise_.kinematics;
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> K = PHt.lazyProduct(S.inverse());
  ApplyCorrection(K.lazyProduct(residual));
  SubtractOuter(K, PHt, &P_);  // K H P, with H P = (P Hᵀ)ᵀ
}

void LegOdometryEkf::UpdateGravityDirection(const Eigen::Vector3d& z_B, double sigma) {
  const Eigen::Vector3d predicted_B = R_.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d residual = z_B - predicted_B;
  // R = R̂ Exp(δθ): Rᵀ e_z ≈ R̂ᵀ e_z + [R̂ᵀ e_z]× δθ.
  const Eigen::Matrix3d H_theta = Skew(predicted_B);  // H is zero elsewhere
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> PHt =
      P_.middleCols<3>(kTheta).lazyProduct(H_theta.transpose());
  Eigen::Matrix3d S = H_theta * PHt.middleRows<3>(kTheta);
  S.diagonal().array() += sigma * sigma;
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> K = PHt.lazyProduct(S.inverse());
  ApplyCorrection(K.lazyProduct(residual));
  SubtractOuter(K, PHt, &P_);
}

void LegOdometryEkf::UpdateAttitude(const Eigen::Matrix3d& R_meas, double sigma_tilt,
                                    double sigma_yaw) {
  // R = R̂ Exp(δθ): the residual is δθ itself, H = I on δθ.
  const Eigen::Vector3d residual =
      QuaternionLog(Eigen::Quaterniond(R_.transpose() * R_meas).normalized());
  const Eigen::Vector3d z_B = R_.transpose() * Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d noise = sigma_tilt * sigma_tilt * Eigen::Matrix3d::Identity() +
                          (sigma_yaw * sigma_yaw - sigma_tilt * sigma_tilt) * z_B * z_B.transpose();
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> PHt = P_.middleCols<3>(kTheta);
  const Eigen::Matrix3d S = PHt.middleRows<3>(kTheta) + noise;
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> K = PHt.lazyProduct(S.inverse());
  ApplyCorrection(K.lazyProduct(residual));
  SubtractOuter(K, PHt, &P_);
}

double LegOdometryEkf::UpdateVelocityAlong(const Eigen::Vector3d& t_I, double z, double sigma) {
  // H = tᵀ on δv.
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxState, 1> PHt =
      P_.middleCols<3>(kV).lazyProduct(t_I);
  const double S = t_I.dot(PHt.segment<3>(kV)) + sigma * sigma;
  const double residual = z - t_I.dot(v_);
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxState, 1> K = PHt / S;
  ApplyCorrection(K * residual);
  SubtractOuter(K, PHt, &P_);
  return residual * residual / S;
}

double LegOdometryEkf::UpdateDelayedBodyVelocity(const Eigen::Vector3d& v_B,
                                                 const Eigen::Matrix3d& cov_B,
                                                 const Eigen::Vector3d& v_then_I,
                                                 const Eigen::Matrix3d& R_then) {
  // h = Rᵀ v, R = R̂ Exp(δθ): ∂h/∂δv = R̂ᵀ, ∂h/∂δθ = [R̂ᵀ v]×.
  const Eigen::Vector3d residual = v_B - R_then.transpose() * v_then_I;
  const Eigen::Matrix3d H_v = R_.transpose();
  const Eigen::Matrix3d H_theta = Skew(R_.transpose() * v_);
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> PHt =
      P_.middleCols<3>(kV).lazyProduct(H_v.transpose()) +
      P_.middleCols<3>(kTheta).lazyProduct(H_theta.transpose());
  const Eigen::Matrix3d S =
      H_v * PHt.middleRows<3>(kV) + H_theta * PHt.middleRows<3>(kTheta) + cov_B;
  const Eigen::Matrix3d S_inv = S.inverse();
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxState, 3> K = PHt.lazyProduct(S_inv);
  ApplyCorrection(K.lazyProduct(residual));
  SubtractOuter(K, PHt, &P_);
  return residual.dot(S_inv * residual);
}

void LegOdometryEkf::ApplyCorrection(
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxState, 1>& dx) {
  p_ += dx.segment<3>(kP);
  v_ += dx.segment<3>(kV);
  R_ = R_ * RotationExp(dx.segment<3>(kTheta));
  b_a_ += dx.segment<3>(kBa);
  b_g_ += dx.segment<3>(kBg);
  for (int i = 0; i < num_legs_; ++i) feet_[i] += dx.segment<3>(Foot(i));
}

void LegOdometryEkf::ResetContact(int leg, const Eigen::Vector3d& p_BWi_B) {
  feet_[leg] = p_ + R_ * p_BWi_B;
  // The new anchor is the torso position plus a kinematic offset: it is correlated with every
  // state exactly as the position is (orientation's lever arm neglected), plus its own noise.
  // Copying the position's row and column keeps P positive semi-definite.
  const int f = Foot(leg);
  P_.block(f, 0, 3, n_) = P_.block(kP, 0, 3, n_);
  P_.block(0, f, n_, 3) = P_.block(0, kP, n_, 3);
  P_.block<3, 3>(f, f) = P_.block<3, 3>(kP, kP);
  P_.block<3, 3>(f, f).diagonal().array() += noise_.kinematics * noise_.kinematics;
}

bool LegOdometryEkf::healthy() const {
  // The diagonal stands for all of P: a non-finite entry reaches it through the next update.
  return p_.allFinite() && v_.allFinite() && R_.allFinite() && P_.diagonal().allFinite() &&
         (P_.diagonal().array() > -1e-9).all();
}

}  // namespace skate::plugins::ekf
