"""The NAO model against the facts table (models/nao/nao_h25_v50.yaml) and the issue's figures."""

import numpy as np
import pytest
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.framework import DiagramBuilder

from drake_cpg.nao import urdf
from drake_cpg.nao.joints import COUPLED_JOINT, FSRS, JOINTS, MOTORS, facts, model_path
from drake_cpg.nao.motors import motor_table


@pytest.fixture(scope="module")
def plant():
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=1e-3, discrete_contact_approximation="sap"), builder)
    Parser(plant).AddModels(str(model_path()))
    plant.Finalize()
    return plant


def _distance(plant, a, b):
    ctx = plant.CreateDefaultContext()
    return plant.CalcRelativeTransform(ctx, plant.GetFrameByName(a),
                                       plant.GetFrameByName(b)).translation()


def test_committed_urdf_is_what_the_generator_writes():
    assert model_path().read_text() == urdf.urdf_text()


def test_total_mass(plant):
    mass = plant.CalcTotalMass(plant.CreateDefaultContext())
    assert mass == pytest.approx(5.305, rel=0.005)
    assert mass == pytest.approx(facts()["total_mass_kg"], rel=1e-6)


def test_leg_lengths(plant):
    for side in "LR":
        thigh = _distance(plant, f"{side}Thigh", f"{side}Tibia")
        tibia = _distance(plant, f"{side}Tibia", f"{side}AnklePitch")
        assert np.linalg.norm(thigh) == pytest.approx(0.100, abs=1e-9)
        assert np.linalg.norm(tibia) == pytest.approx(0.1029, abs=1e-9)
        sole = _distance(plant, f"{side.lower()}_ankle", f"{side.lower()}_sole")
        assert sole == pytest.approx([0, 0, -0.04511], abs=1e-9)
    hip = _distance(plant, "torso", "LPelvis")
    assert hip == pytest.approx([0.0, 0.05, -0.085], abs=1e-9)
    assert _distance(plant, "torso", "RPelvis") == pytest.approx([0.0, -0.05, -0.085], abs=1e-9)


def test_every_joint_limit(plant):
    for j in facts()["joints"]:
        joint = plant.GetJointByName(j["name"])
        assert joint.position_lower_limits()[0] == pytest.approx(j["lower_rad"], abs=1e-9)
        assert joint.position_upper_limits()[0] == pytest.approx(j["upper_rad"], abs=1e-9)
        assert joint.velocity_upper_limits()[0] == pytest.approx(j["velocity_rad_s"], abs=1e-9)
    assert {j["name"] for j in facts()["joints"]} == set(JOINTS)


def test_one_actuator_per_motor_with_its_dc_motor_and_rotor_inertia(plant):
    by_name = {j["name"]: j for j in facts()["joints"]}
    names = [plant.get_joint_actuator(i).name() for i in plant.GetJointActuatorIndices()]
    assert names == list(MOTORS)  # actuator order is the project's motor order
    for name in MOTORS:
        a = plant.GetJointActuatorByName(name)
        motor = motor_table()[name]
        # The voltage limit caps the command at the stall torque; the back-EMF is the
        # motor's joint damping (drake_cpg.nao.motors).
        assert a.effort_limit() == pytest.approx(motor.stall_torque)
        assert plant.GetJointByName(name).default_damping() == pytest.approx(motor.damping)
        assert a.default_gear_ratio() == pytest.approx(by_name[name]["gear_reduction"])
        assert a.default_reflected_inertia() == pytest.approx(
            urdf.ROTOR_INERTIA * by_name[name]["gear_reduction"] ** 2)
    assert not plant.HasJointActuatorNamed(COUPLED_JOINT)
    # The one HipYawPitch motor damps both joints through the coupler, once.
    assert plant.GetJointByName(COUPLED_JOINT).default_damping() == 0.0


def test_hip_yaw_pitch_coupler(plant):
    assert plant.num_constraints() == 1
    ctx = plant.CreateDefaultContext()
    (cid,) = plant.GetConstraintIds()
    assert plant.GetConstraintActiveStatus(ctx, cid)


def test_sensor_frames_and_fsr_spheres(plant):
    frames = {f["name"]: f for f in facts()["frames"]}
    for name in frames:
        assert plant.HasFrameNamed(name)
    for fsr in FSRS:
        f = frames[f"{fsr}_frame"]
        X = _distance(plant, f["parent"], f"{fsr}_frame")
        assert X == pytest.approx(f["xyz_m"], abs=1e-12)
    # The optical frame composed onto the head keeps the facts' placement.
    X = _distance(plant, "Head", "CameraTop_optical_frame")
    assert X == pytest.approx(frames["CameraTop_frame"]["xyz_m"], abs=1e-9)
