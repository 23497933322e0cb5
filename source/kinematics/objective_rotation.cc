#include <ice_impact/kinematics/objective_rotation.h>

#include <cmath>

namespace IceImpact
{
  namespace Kinematics
  {
    Tensor<2, 3>
    rotation_matrix(const Tensor<1, 3> &axis, const double angle)
    {
      const Tensor<1, 3> n = axis / axis.norm();
      Tensor<2, 3>       K; // cross-product matrix: K v = n × v
      K[0][1] = -n[2];
      K[0][2] = n[1];
      K[1][0] = n[2];
      K[1][2] = -n[0];
      K[2][0] = -n[1];
      K[2][1] = n[0];
      Tensor<2, 3> R = dealii::unit_symmetric_tensor<3>();
      R += std::sin(angle) * K + (1. - std::cos(angle)) * (K * K);
      return R;
    }
  } // namespace Kinematics
} // namespace IceImpact
