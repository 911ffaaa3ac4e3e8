#include "trady/dynamics/assembly.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace trady {

UnitModel UnitModel::trady_unit() { return {trady_unit_body(), RotorConfiguration::trady_unit()}; }

RotorConfiguration UnitModel::rotors_about_center_of_mass() const {
  return rotors.transformed(Eigen::Isometry3d(Eigen::Translation3d(-body.center_of_mass_m)));
}

AssembledModel assemble(const UnitModel& female, const UnitModel& male, double docked_distance_m) {
  if (!(docked_distance_m > 0.0) || !std::isfinite(docked_distance_m)) {
    throw std::invalid_argument(
        "assemble: the docked distance between the units' centres of mass must be > 0 [m], got " +
        std::to_string(docked_distance_m));
  }
  validate(female.body);
  validate(male.body);

  // Poses in the female's CoG frame: the male's CoG sits docked_distance ahead along +x, yawed by −π
  // (equation:standby with d_st = docked distance).
  const Eigen::Isometry3d female_cog_in_female = Eigen::Isometry3d(Eigen::Translation3d(female.body.center_of_mass_m));
  const Eigen::Isometry3d female_frame_in_female_cog = female_cog_in_female.inverse();
  const Eigen::Isometry3d male_cog_in_female_cog = Eigen::Translation3d(docked_distance_m, 0.0, 0.0) *
                                                   Eigen::AngleAxisd(-std::numbers::pi, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d male_frame_in_female_cog =
      male_cog_in_female_cog * Eigen::Translation3d(-male.body.center_of_mass_m);

  const BodyProperties pair_in_female_cog =
      combine(female.body.transformed(female_frame_in_female_cog), male.body.transformed(male_frame_in_female_cog));
  const Eigen::Isometry3d female_cog_to_pair_cog(Eigen::Translation3d(-pair_in_female_cog.center_of_mass_m));

  AssembledModel assembled{
      pair_in_female_cog.transformed(female_cog_to_pair_cog),
      RotorConfiguration::combine(female.rotors, female_cog_to_pair_cog * female_frame_in_female_cog, male.rotors,
                                  female_cog_to_pair_cog * male_frame_in_female_cog),
      female_cog_to_pair_cog * female_frame_in_female_cog,
      female_cog_to_pair_cog * male_frame_in_female_cog,
  };
  assembled.body.center_of_mass_m.setZero();  // exactly, rather than a round-off of ~1e-17 m
  return assembled;
}

}  // namespace trady
