#include "control/characteristic_model.h"

#include <cmath>
#include <stdexcept>

namespace servo {

ParameterBox ParameterBox::from_bandwidth(double varpi, double dt, double o1, double o2, double o3,
                                          double sigma0_floor) {
  ParameterBox box;
  const double w1 = varpi * dt + varpi * dt * dt;
  box.lower = {2.0 - w1 - o1, -1.0 - varpi * dt - o2, sigma0_floor};
  box.upper = {2.0 + w1 + o1, -1.0 + varpi * dt + o2, varpi * dt * dt + o3};
  return box;
}

CharacteristicModel::CharacteristicModel(const CharacteristicModelParameters& p) : p_(p) {
  for (int i = 0; i < 3; ++i) {
    if (!(p.box.lower(i) < p.box.upper(i)))
      throw std::invalid_argument("characteristic model: empty parameter interval");
  }
  if (!(p.box.lower(2) > 0.0))
    throw std::invalid_argument("characteristic model: sigma0 must stay positive");
  theta_ = p.initial.cwiseMax(p.box.lower).cwiseMin(p.box.upper);
  phi_.setZero();
}

void CharacteristicModel::reset(double x, double x_previous, double u) {
  phi_ = {x, x_previous, u};
}

double CharacteristicModel::update(double x, double varsigma) {
  const double prediction_error = x - phi_.dot(theta_);
  if (adapting_) {
    const double d = prediction_error;
    const double em = std::fabs(d) <= p_.dead_zone ? 0.0 : d - std::copysign(p_.dead_zone, d);
    Eigen::Vector3d r =
        (p_.gamma1 * em + p_.gamma2 * varsigma) * phi_ / (p_.eta + phi_.squaredNorm());
    for (int i = 0; i < 3; ++i) {  // eq. (24)
      if ((theta_(i) >= p_.box.upper(i) && r(i) > 0.0) ||
          (theta_(i) <= p_.box.lower(i) && r(i) < 0.0))
        r(i) = 0.0;
    }
    theta_ = (theta_ + r).cwiseMax(p_.box.lower).cwiseMin(p_.box.upper);
  }
  phi_(1) = phi_(0);
  phi_(0) = x;
  return prediction_error;
}

}  // namespace servo
