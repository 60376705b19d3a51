# NAO's joint motors: brushed DC motors behind gear trains. Written by hand from Aldebaran's
# documentation, "NAO H25 - Motors - V3.3" and "V3.2" (doc.aldebaran.com, 1-14/family/nao_h25/;
# the T2 page of the 2.5 documentation repeats the V3.3 table). The joints' gear reductions are
# the facts table's (nao_h25_v50.yaml, gear_reduction), whose velocity limits are these motors'
# no-load speeds through them (8000 rpm / 201.3 = 4.16174 rad/s). docs/nao-model.md, "Motors".
motors:
  RE-max 24:
    no_load_rpm: 8000.0
    stall_torque_mNm: 59.5
    nominal_torque_mNm: 12.3
  RE-max 17:
    no_load_rpm: 11900.0
    stall_torque_mNm: 15.1
    nominal_torque_mNm: 3.4
# Output torque over the motor's torque times the reduction. The documentation gives its joint
# torques "without the ratio efficiency" and no efficiency; 0.8 is a three- or four-stage train
# of small metal gears at 0.93–0.95 a stage (docs/nao-model.md says what the walk makes of 0.65
# and 1).
gear_efficiency: 0.8
# Motor type per joint (V3.3 table). The hands' open–close joints are left out: their 0–1
# "angle" is NAOqi's normalised opening, and no reduction to it is published; they keep the
# facts table's effort and velocity as stall torque and no-load speed.
joints:
  HeadYaw: RE-max 17
  HeadPitch: RE-max 17
  LShoulderPitch: RE-max 17
  LShoulderRoll: RE-max 17
  LElbowYaw: RE-max 17
  LElbowRoll: RE-max 17
  LWristYaw: RE-max 17
  LHipYawPitch: RE-max 24
  LHipRoll: RE-max 24
  LHipPitch: RE-max 24
  LKneePitch: RE-max 24
  LAnklePitch: RE-max 24
  LAnkleRoll: RE-max 24
  RHipRoll: RE-max 24
  RHipPitch: RE-max 24
  RKneePitch: RE-max 24
  RAnklePitch: RE-max 24
  RAnkleRoll: RE-max 24
  RShoulderPitch: RE-max 17
  RShoulderRoll: RE-max 17
  RElbowYaw: RE-max 17
  RElbowRoll: RE-max 17
  RWristYaw: RE-max 17
