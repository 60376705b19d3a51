"""MLR — the Mesencephalic Locomotor Region (midbrain): the policy vector of open CPG parameters
and the payoff that scores a walking trial."""
