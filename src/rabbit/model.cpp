// RABBIT's physical parameters scaled (minnorm/rabbit/model.hpp).
#include "minnorm/rabbit/model.hpp"

#include "minnorm/core/require.hpp"

namespace minnorm::rabbit {

Model Model::scaled(double s) const {
  MINNORM_REQUIRE(s > 0.0, "Model::scaled: scale is ", s, ", expected > 0");
  Model m = *this;
  for (Link* l : {&m.torso, &m.femur, &m.tibia}) {
    l->mass *= s;
    l->inertia *= s;
  }
  m.rotor_inertia *= s;
  m.mass_scale *= s;
  return m;
}

Model default_model(double mass_scale) { return Model{}.scaled(mass_scale); }

}  // namespace minnorm::rabbit
