// The library of the paper's robots (issue 12), each a KinematicArm over its URDF:
//   icub   iCub upper body, torso 3 + two arms of 7 (Sec. IV: the bimanual "8")
//   wam    Barrett WAM 7-DOF (Sec. V: table-tennis strokes)
//   hoap3  Fujitsu HOAP-3 upper body, two arms of 4 (Sec. VI: feeding Robota)
// The sources of every number are cited in configs/robots/<robot>.urdf.
#include "kinematic_arm.hpp"

extern const char* const mimic_icub_urdf;
extern const char* const mimic_wam_urdf;
extern const char* const mimic_hoap3_urdf;

namespace {

using mimic::arms::ArmSpec;
using mimic::arms::KinematicArm;

const ArmSpec& icub_spec() {
  static const ArmSpec s{"icub",
                         mimic_icub_urdf,
                         "configs/robots/icub.urdf (built in)",
                         "root_link",
                         {"r_hand", "l_hand", "chest", "neck_base"}};
  return s;
}
const ArmSpec& wam_spec() {
  static const ArmSpec s{"wam",
                         mimic_wam_urdf,
                         "configs/robots/wam.urdf (built in)",
                         "wam_base",
                         {"wam_tool", "wam_racket", "wam_link_4"}};
  return s;
}
const ArmSpec& hoap3_spec() {
  static const ArmSpec s{"hoap3",
                         mimic_hoap3_urdf,
                         "configs/robots/hoap3.urdf (built in)",
                         "body",
                         {"r_hand", "l_hand", "r_elbow", "l_elbow"}};
  return s;
}

// One class per robot (the SDK keeps a plugin's id per class), made by one template.
template <const ArmSpec& (*Spec)()>
class Arm final : public KinematicArm {
 public:
  explicit Arm(const mimic::sdk::Config& c) : KinematicArm(Spec(), c) {}
};
using Icub = Arm<&icub_spec>;
using Wam = Arm<&wam_spec>;
using Hoap3 = Arm<&hoap3_spec>;

}  // namespace

MIMIC_EXPORT_PLUGINS(
    MIMIC_ROBOT(Icub, "icub", "1.0.0",
                "iCub upper body (iKin v1 DH: torso_pitch/roll/yaw + l_ and r_shoulder_pitch, "
                "shoulder_roll, shoulder_yaw, elbow, wrist_prosup, wrist_pitch, wrist_yaw: 17 "
                "joints, iKin's limits); frames r_hand, l_hand (iKin's end effectors), chest, "
                "neck_base; kinematic or MuJoCo backend, joint or task space (Sec. IV). "
                "Sources: robotology/icub-main iKin (iCubArm v1 DH and limits) and iDyn (masses), "
                "icub-models iCubLisboa01 (efforts); velocity limits chosen (2 rad/s); commits "
                "and details in configs/robots/icub.urdf",
                mimic::sdk::params_toml(mimic::arms::table())),
    MIMIC_ROBOT(Wam, "wam", "1.0.0",
                "Barrett WAM 7-DOF (Barrett's DH table and joint limits, libbarrett masses: "
                "base_yaw, shoulder_pitch, shoulder_yaw, elbow, wrist_yaw, wrist_pitch, "
                "palm_yaw); frames wam_tool (the tool plate, 0.91 m up at q = 0), wam_racket (a "
                "table-tennis racket's blade, 0.25 m beyond the plate), wam_link_4; "
                "kinematic or MuJoCo backend, joint or task space (Sec. V). Sources: Barrett's "
                "WAM Arm User's Manual (Tables 5-6: DH and stops), libbarrett wam7w.conf "
                "(masses), jhu-lcsr/barrett_model (efforts); velocity limits (3 rad/s) and the "
                "racket chosen; commits and details in configs/robots/wam.urdf",
                mimic::sdk::params_toml(mimic::arms::table())),
    MIMIC_ROBOT(Hoap3, "hoap3", "1.0.0",
                "Fujitsu HOAP-3 upper body (the manual's modified DH and limits: l_ and "
                "l_shoulder_pitch, shoulder_roll, shoulder_torsion, elbow: 8 joints); frames "
                "r_hand, l_hand (0.171 m along the forearm, approximate), r_elbow, l_elbow; "
                "kinematic or MuJoCo backend, joint or task space (Sec. VI). Sources: Fujitsu's "
                "HOAP-3 Instruction Manual (Table 6.1-2 DH, Table 6.4-1 limits, Table 6.5-1 "
                "torques); masses approximate and velocity limits (3 rad/s) chosen; details in "
                "configs/robots/hoap3.urdf",
                mimic::sdk::params_toml(mimic::arms::table())))
