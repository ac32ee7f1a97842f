#pragma once
// An error-state EKF fusing the IMU and leg kinematics (as in Bloesch et al., the estimator the
// paper uses): state = base position p, velocity v, orientation R (I ← B), each contact point's
// position p_i, accelerometer and gyro biases. The IMU drives the prediction; each loaded
// contact's kinematically measured position relative to the torso is the measurement. A planted
// contact is held stationary; a gliding one moves along its glide direction with the torso's
// velocity there (its process noise takes the legs' own motion), so leg odometry says nothing
// about the glide velocity — that is left to the IMU, as in the paper, and to what measures it:
// the wheels' encoders and an external velocity (UpdateVelocityAlong, UpdateDelayedBodyVelocity).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace skate::plugins::ekf {

inline constexpr int kMaxLegs = 8;
inline constexpr int kMaxState = 15 + 3 * kMaxLegs;

struct EkfNoise {
  double accelerometer{0.05};       // m/s²/√Hz
  double gyro{0.005};               // rad/s/√Hz
  double accelerometer_bias{1e-3};  // m/s³/√Hz random walk
  double gyro_bias{1e-4};           // rad/s²/√Hz
  double foot_stance{0.002};        // m/√Hz, a planted (or across-glide) contact
  // m/√Hz, along a skate's glide, beyond the torso's own velocity there (the legs' motion)
  double foot_glide{0.1};
  double foot_swing{10.0};   // m/√Hz, a leg in the air
  double kinematics{0.005};  // m, contact position from joint encoders
};

class LegOdometryEkf {
 public:
  using StateCov = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxState, kMaxState>;

  void Configure(int num_legs, const EkfNoise& noise, const Eigen::Vector3d& g_I);
  // Starts from a pose and contacts (world positions), at rest, with zero biases.
  void Reset(const Eigen::Vector3d& p_IB_I, const Eigen::Quaterniond& q_IB,
             const Eigen::Vector3d* p_IWi_I);
  // IMU prediction over dt. f_B: specific force, w_B: angular rate (both measured, in B).
  void Predict(const Eigen::Vector3d& f_B, const Eigen::Vector3d& w_B, double dt,
               const bool* in_contact, const Eigen::Vector3d* glide_I);
  // Kinematic measurement of leg i's contact relative to the torso, in B.
  void UpdateContact(int leg, const Eigen::Vector3d& p_BWi_B);
  // The IMU's own attitude (its AHRS output) as a measurement of the gravity direction in B,
  // z_B = Rᵀ e_z, with `sigma` per axis: it makes roll and pitch observable while the skates
  // glide (leg odometry alone sees no velocity along the glide to correct them with).
  void UpdateGravityDirection(const Eigen::Vector3d& z_B, double sigma);
  // The IMU's whole attitude as a measurement of R (residual Log(R̂ᵀ R_meas) in B): `sigma_tilt`
  // per axis for roll and pitch, `sigma_yaw` about the vertical. Yaw from the AHRS drifts far
  // less than the integrated gyro, so it keeps the heading (and the gyro's z bias) observable
  // while the skates glide; `R_meas` must already carry the run's yaw offset (see the caller).
  void UpdateAttitude(const Eigen::Matrix3d& R_meas, double sigma_tilt, double sigma_yaw);
  // A scalar measurement of the torso's velocity along the unit direction t_I (in I): z = t·v,
  // σ = `sigma` m/s. A rolling wheel's encoder gives one (the caller takes the wheel centre's
  // motion relative to the torso out of z). Returns the normalised innovation squared.
  double UpdateVelocityAlong(const Eigen::Vector3d& t_I, double z, double sigma);
  // A measurement of the torso's velocity in B, v_B with covariance `cov_B`, taken at an
  // earlier time whose estimate was v_then_I, R_then: the innovation is formed against that
  // estimate and applied now (the error is taken as constant over the latency). Returns the
  // normalised innovation squared (3 dof).
  double UpdateDelayedBodyVelocity(const Eigen::Vector3d& v_B, const Eigen::Matrix3d& cov_B,
                                   const Eigen::Vector3d& v_then_I, const Eigen::Matrix3d& R_then);
  // Re-anchors a leg's contact state at touch-down (decorrelated, large uncertainty).
  void ResetContact(int leg, const Eigen::Vector3d& p_BWi_B);

  const Eigen::Vector3d& p_IB_I() const { return p_; }
  const Eigen::Vector3d& v_IB_I() const { return v_; }
  Eigen::Quaterniond q_IB() const { return Eigen::Quaterniond(R_); }
  const Eigen::Matrix3d& R_IB() const { return R_; }
  const Eigen::Vector3d& p_IWi_I(int leg) const { return feet_[leg]; }
  const Eigen::Vector3d& gyro_bias() const { return b_g_; }
  const Eigen::Vector3d& accelerometer_bias() const { return b_a_; }
  const StateCov& covariance() const { return P_; }
  bool healthy() const;

 private:
  int Foot(int leg) const { return 15 + 3 * leg; }
  void ApplyCorrection(const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxState, 1>& dx);
  int n_{15};
  int num_legs_{0};
  EkfNoise noise_;
  Eigen::Vector3d g_I_{0.0, 0.0, -9.81};
  Eigen::Vector3d p_, v_, b_a_, b_g_;
  Eigen::Matrix3d R_;
  Eigen::Vector3d feet_[kMaxLegs];
  StateCov P_;
  // The columns of δv and δθ of F P, before (F P) Fᵀ changes them (Predict).
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxState, 6> left_;
  // A gliding contact's rows of F (Predict).
  struct GlideRows {
    int leg{0};
    Eigen::Matrix3d F_v, F_theta;
  };
  GlideRows glide_rows_[kMaxLegs];
};

}  // namespace skate::plugins::ekf
