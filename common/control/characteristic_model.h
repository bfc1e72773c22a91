#pragma once
#include <Eigen/Core>

namespace servo {

// Parameter box of section 4.2 for Theta = [rho1, rho2, sigma0]:
//   rho1   in [2 - w dt - w dt^2 - o1, 2 + w dt + w dt^2 + o1]
//   rho2   in [-1 - w dt - o2, -1 + w dt + o2]
//   sigma0 in (0, w dt^2 + o3]
// (the printed bounds are garbled; this is the symmetric reading).
struct ParameterBox {
  Eigen::Vector3d lower{1.0, -1.0, 1e-9};
  Eigen::Vector3d upper{2.0, 0.0, 1.0};

  static ParameterBox from_bandwidth(double varpi, double dt, double o1, double o2, double o3,
                                     double sigma0_floor);
};

// What a ParameterBox is derived from, kept so that another period can
// derive its own box.
struct ParameterInterval {
  double varpi = 50.0;  // 1/s
  double o1 = 0.0, o2 = 0.0, o3 = 0.0;
  double sigma0_floor = 1e-6;
  ParameterBox box(double dt) const {
    return ParameterBox::from_bandwidth(varpi, dt, o1, o2, o3, sigma0_floor);
  }
};

struct CharacteristicModelParameters {
  double gamma1 = 0.2;       // Gamma_1, weight of the model estimation error
  double gamma2 = 0.05;      // Gamma_2, weight of the switching surface
  double eta = 0.95;         // eta > 0 regularises the normalisation
  double dead_zone = 0.005;  // iota of e_m, in model units of x
  ParameterBox box;
  ParameterInterval interval;  // what `box` was derived from, when read from a file
  Eigen::Vector3d initial{1.9, -0.9, 1e-3};
};

// x(k+1) = rho1 x(k) + rho2 x(k-1) + sigma0 u(k) + Delta(k)   (eq. 23), with
// the projection adaptation law (eq. 24-25). The printed e_m = d - iota sign(d)
// flips sign for |d| < iota; it is read here as the dead zone it is meant to
// be: e_m = 0 for |d| <= iota, d - iota sign(d) beyond. After the projected
// increment the estimate is clipped to the box, because a step from inside
// can otherwise overshoot a bound that eq. (24) only guards on the boundary.
class CharacteristicModel {
 public:
  explicit CharacteristicModel(const CharacteristicModelParameters& p);

  // Seeds the data vector with a plant at rest (or moving at a constant
  // speed) at position x with input u.
  void reset(double x, double x_previous, double u);
  // Adapts with the new output x(k) and the switching surface value
  // varsigma(k) (0 in open loop), returns the one-step prediction error
  // x(k) - xhat(k) made before adapting.
  double update(double x, double varsigma);
  // Records the input u(k) applied after the update.
  void set_input(double u) { phi_(2) = u; }

  double predict_next(double u) const {
    return theta_(0) * phi_(0) + theta_(1) * phi_(1) + theta_(2) * u;
  }
  const Eigen::Vector3d& theta() const { return theta_; }
  // Phi(k) = [x(k), x(k-1), u(k)] once update() and set_input() ran.
  const Eigen::Vector3d& data() const { return phi_; }
  void set_adaptation(bool on) { adapting_ = on; }
  const CharacteristicModelParameters& parameters() const { return p_; }

 private:
  CharacteristicModelParameters p_;
  Eigen::Vector3d theta_;
  Eigen::Vector3d phi_;  // Phi(k-1) until update() shifts it
  bool adapting_ = true;
};

}  // namespace servo
