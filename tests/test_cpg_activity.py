"""The CPG layer's activity: its switch (start, stop, restart mid-ramp) and the system that
samples the MLR's walk signal."""

import math

import numpy as np
import pytest

from drake_cpg.cpg.activity import GaitActivity, activity_level, start_switch, switch_at
from drake_cpg.cpg.layer_kernels import activity_ramp


def test_a_start_at_zero_is_the_onset_ramp_to_the_last_bit():
    # The walk without a stop must stay what it was: ρ = smoothstep(t / onset) exactly.
    onset = 1.3
    switch = start_switch(True, onset, 0.7)
    for t in np.linspace(0.0, 2.0, 41):
        u = min(t / onset, 1.0)
        expected = (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u) / onset if u < 1 else 0.0)
        assert activity_ramp.compiled(switch, t) == expected
    # No onset: walking from the first instant; standing: no oscillation at all.
    assert activity_ramp.compiled(start_switch(True, 0.0, 1.0), 0.0) == (1.0, 0.0)
    assert activity_ramp.compiled(start_switch(False, 1.0, 1.0), 5.0) == (0.0, 0.0)
    # A hold's zeros before its first sample: standing, not a division by zero.
    assert activity_ramp.compiled(np.zeros(3), 0.2) == (0.0, 0.0)


def test_a_stop_falls_from_where_the_activity_was_and_a_restart_resumes_there():
    onset, stop = 1.0, 0.5
    walking = start_switch(True, onset, stop)
    # Stopped mid-onset at t = 0.4 (a = 0.4): no jump, then down at 1/stop to 0 at 0.6 s.
    stopping = switch_at(walking, 0.4, False, onset, stop)
    assert activity_level(stopping, 0.4) == pytest.approx(activity_level(walking, 0.4))
    assert activity_level(stopping, 0.5) == pytest.approx(0.2)
    assert activity_level(stopping, 0.6) == pytest.approx(0.0, abs=1e-12)
    assert activity_level(stopping, 0.61) == 0.0 and activity_level(stopping, 9.0) == 0.0
    # Asked again while it falls (t = 0.5, a = 0.2): back up from 0.2, no jump.
    again = switch_at(stopping, 0.5, True, onset, stop)
    assert activity_level(again, 0.5) == pytest.approx(0.2)
    assert activity_level(again, 1.0) == pytest.approx(0.7)
    # The same request twice keeps the ramp (a switch re-timed at every sample would stall).
    np.testing.assert_array_equal(switch_at(again, 0.8, True, onset, stop), again)
    # The ramp's rate is ρ's derivative on the way down too (the LLJ's D term reads it).
    h = 1e-6
    rho, rate = activity_ramp.compiled(stopping, 0.45)
    fd = (activity_ramp.compiled(stopping, 0.45 + h)[0]
          - activity_ramp.compiled(stopping, 0.45 - h)[0]) / (2 * h)
    assert rate < 0 and rate == pytest.approx(fd, rel=1e-6)
    # A stop of 0 s drops to standing at once.
    assert activity_level(switch_at(walking, 3.0, False, onset, 0.0), 3.0) == 0.0


def test_the_system_switches_at_the_sample_where_walk_changes():
    activity = GaitActivity(1.0, 0.5, 0.01)
    context = activity.CreateDefaultContext()
    activity.walk_input.FixValue(context, [1.0])
    np.testing.assert_array_equal(activity.activity_output.Eval(context), [0.0, 0.0, 1.0])
    context.SetTime(2.0)
    activity.walk_input.FixValue(context, [0.0])
    # The output already is the stop from now (a layer sampling now gets no jump) ...
    np.testing.assert_allclose(activity.activity_output.Eval(context), [2.0, 1.0, -0.5])
    # ... and the sample keeps it.
    context.SetDiscreteState(activity.EvalUniquePeriodicDiscreteUpdate(context))
    context.SetTime(2.3)
    np.testing.assert_allclose(activity.activity_output.Eval(context), [2.0, 1.0, -0.5])
    assert activity_level(activity.activity_output.Eval(context), 2.3) == pytest.approx(0.4)
    # Starting standing: nothing moves until walk rises.
    standing = GaitActivity(1.0, 0.5, 0.01, initial_walk=False)
    ctx = standing.CreateDefaultContext()
    standing.walk_input.FixValue(ctx, [0.0])
    assert activity_level(standing.activity_output.Eval(ctx), 5.0) == 0.0
    assert standing.activity_output.Eval(ctx)[2] == -math.inf
