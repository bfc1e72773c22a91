#pragma once
#include <Eigen/Core>

namespace servo {

// The characteristic model run free on the plant's input, as section 4.3
// compares it with the original model:
//   x_cm(k+1) = rho1 x_cm(k) + rho2 x_cm(k-1) + sigma0 u(k)
// with the estimates the identification holds at k. Its difference from the
// plant's output is the paper's modeling error; CharacteristicModel::update()
// returns a one-step prediction error instead, which restarts from the
// measured x(k) every sample and so never accumulates.
class CharacteristicModelOutput {
 public:
  // Starts the model's own output history at the plant's x(k), x(k-1).
  void reset(double x, double x_previous) {
    x_ = x;
    x_previous_ = x_previous;
  }
  // One model period on the input u(k) with the estimates theta = [rho1,
  // rho2, sigma0]; returns x_cm(k+1).
  double advance(const Eigen::Vector3d& theta, double u) {
    const double next = theta(0) * x_ + theta(1) * x_previous_ + theta(2) * u;
    x_previous_ = x_;
    x_ = next;
    return next;
  }
  double output() const { return x_; }

 private:
  double x_ = 0.0;
  double x_previous_ = 0.0;
};

}  // namespace servo
