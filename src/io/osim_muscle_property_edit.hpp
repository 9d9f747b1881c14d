#pragma once
// Writes new values of muscle properties into the text of an `.osim` file, changing nothing
// else: every other byte of the file (comments, layout, number formats, other muscles) is kept,
// so a calibrated model differs from its input only where a value was estimated (issue 17).
// The values go where OpenSim reads them, per muscle type:
//   optimal fiber length   <optimal_fiber_length>            every Muscle
//   tendon slack length    <tendon_slack_length>             every Muscle
//   tendon strain at one   DeGrooteFregly2016Muscle <tendon_strain_at_one_norm_force>,
//   normalised force       Millard2012*Muscle <TendonForceLengthCurve><strain_at_one_norm_force>,
//                          Thelen2003Muscle <FmaxTendonStrain>
// An existing value's text is replaced in place (its surrounding white space kept); an absent
// property (OpenSim then uses its default) is inserted as the muscle's first child, on a line of
// its own with the indentation of the muscle's first property. Numbers are written in the
// shortest text that reads back to the same double.
#include <string>
#include <vector>

namespace musco {

enum class MuscleProperty { OptimalFiberLength, TendonSlackLength, TendonStrainAtOneNormForce };

struct MusclePropertyEdit {
  std::string muscle;
  MuscleProperty property = MuscleProperty::OptimalFiberLength;
  double value = 0;
};

/// `text`: the whole `.osim` file; `file` names it in messages. Throws InputError naming the
/// file and line for a muscle that is not in the model (or is there twice) and for a muscle
/// type without a tendon-strain property.
std::string editMuscleProperties(const std::string& text, const std::string& file,
                                 const std::vector<MusclePropertyEdit>& edits);

}  // namespace musco
