"""The physical quantities of config keys: SI units, and the range a config may give each, with why.

A key's name carries its unit (`_m`, `_kg`, `_s`, `_m_s`, `_deg`); its annotation, one of these, carries its
range. The upper bounds are generous: each lies far beyond every robot, pool and field of the four papers, so
that a slip (`robot.mass_kg=1e300`, a misplaced exponent) is refused when the sweep is planned (exit 2,
naming the key and the bound) instead of becoming a run that overflows, allocates without end or means
nothing. `tests/test_quantities.py` holds every conf entry inside them and every numeric key to one of them.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

LENGTH_MAX_M = 100.0  # physics: the robots are under 1 m, the pools and fields under 25 m
MASS_MAX_KG = 1000.0  # physics: the robots weigh 0.01-10 kg; a tonne is a car
INERTIA_MAX_KG_M2 = 1000.0  # physics: a tonne at 1 m: far above any of the robots' 1e-6-1 kg m²
DENSITY_MAX_KG_M3 = 25000.0  # physics: osmium, the densest element, is 22,590 kg/m³
VISCOSITY_MAX_PA_S = 1000.0  # physics: water is 1e-3 Pa s, honey about 10
DURATION_MAX_S = 3600.0  # chosen: an episode or a control period is at most an hour (each step is kept in memory)
SPEED_MAX_M_S = 100.0  # physics: the robots swim and walk under 1 m/s; 100 m/s is a racing car
ANGULAR_SPEED_MAX_RAD_S = 10000.0  # physics: hobby servos turn at 5-10 rad/s, a fin's resonance is under 100
FREQUENCY_MAX_HZ = 1000.0  # physics: the fins beat at 0.1-10 Hz; IMUs sample at up to a few hundred Hz
WAVE_FREQUENCY_MAX_HZ = 100.0  # physics: a commanded wave's frequency; the servos follow under 10 Hz
FORCE_MAX_N = 100000.0  # physics: the thrusters and legs push 0.1-50 N; 1e5 N lifts 10 tonnes
TORQUE_MAX_NM = 10000.0  # physics: the servos stall at 0.1-5 N m
VOLTAGE_MAX_V = 1000.0  # physics: the µBot's coils take 5 V; 1 kV is beyond any hobby driver
COEFFICIENT_MAX = 1.0e6  # chosen: every stiffness, damping, gain and rate in the papers is under 1e3 in SI;
# a thousand-fold margin, and products of such coefficients with the states stay far inside a float's range
ANGLE_SPAN_MAX_DEG = 180.0  # physics: a limit, band or noise of an angle is at most half a turn
RADIAN_SPAN_MAX = 3.141592653589793  # physics: the same half turn, in radians
PHASE_MAX_DEG = 360.0  # physics: a wave's phase lies within a turn, either way
SEED_LIMIT = 2**32  # numpy's global seed (np.random.seed) takes 0 ≤ seed < 2³²
EPISODE_STEPS_MAX = 1_000_000  # chosen: an hour of 3.6-ms control steps; the papers' episodes are 100-1000 steps
EPISODES_MAX = 1_000_000  # chosen: the papers' searches take 15-200 episodes (or samples of one)
ENV_STEPS_MAX = 10_000_000_000  # chosen: ten billion env steps, weeks of a GPU; the papers' budgets are under 1e7
WORKERS_MAX = 1024  # chosen: envs or threads of one run; each env holds its own copy of the robot's physics

Length = Annotated[float, Field(gt=0, le=LENGTH_MAX_M)]
LengthOrZero = Annotated[float, Field(ge=0, le=LENGTH_MAX_M)]
SignedLength = Annotated[float, Field(ge=-LENGTH_MAX_M, le=LENGTH_MAX_M)]
Mass = Annotated[float, Field(gt=0, le=MASS_MAX_KG)]
MassOrZero = Annotated[float, Field(ge=0, le=MASS_MAX_KG)]
Inertia = Annotated[float, Field(gt=0, le=INERTIA_MAX_KG_M2)]
InertiaOrZero = Annotated[float, Field(ge=0, le=INERTIA_MAX_KG_M2)]
Density = Annotated[float, Field(gt=0, le=DENSITY_MAX_KG_M3)]
ViscosityOrZero = Annotated[float, Field(ge=0, le=VISCOSITY_MAX_PA_S)]
Duration = Annotated[float, Field(gt=0, le=DURATION_MAX_S)]
DurationOrZero = Annotated[float, Field(ge=0, le=DURATION_MAX_S)]
Speed = Annotated[float, Field(gt=0, le=SPEED_MAX_M_S)]
SpeedOrZero = Annotated[float, Field(ge=0, le=SPEED_MAX_M_S)]
AngularSpeed = Annotated[float, Field(gt=0, le=ANGULAR_SPEED_MAX_RAD_S)]
Frequency = Annotated[float, Field(gt=0, le=FREQUENCY_MAX_HZ)]
WaveFrequency = Annotated[float, Field(gt=0, le=WAVE_FREQUENCY_MAX_HZ)]
Force = Annotated[float, Field(gt=0, le=FORCE_MAX_N)]
SignedForce = Annotated[float, Field(ge=-FORCE_MAX_N, le=FORCE_MAX_N)]
Torque = Annotated[float, Field(gt=0, le=TORQUE_MAX_NM)]
Voltage = Annotated[float, Field(gt=0, le=VOLTAGE_MAX_V)]
Coefficient = Annotated[float, Field(gt=0, le=COEFFICIENT_MAX)]
CoefficientOrZero = Annotated[float, Field(ge=0, le=COEFFICIENT_MAX)]
SignedCoefficient = Annotated[float, Field(ge=-COEFFICIENT_MAX, le=COEFFICIENT_MAX)]
GrowthFactor = Annotated[float, Field(gt=1, le=COEFFICIENT_MAX)]  # a factor a value may grow (or shrink) by
Angle = Annotated[float, Field(ge=-ANGLE_SPAN_MAX_DEG, le=ANGLE_SPAN_MAX_DEG)]
AngleSpan = Annotated[float, Field(gt=0, le=ANGLE_SPAN_MAX_DEG)]
AngleSpanOrZero = Annotated[float, Field(ge=0, le=ANGLE_SPAN_MAX_DEG)]
Phase = Annotated[float, Field(ge=-PHASE_MAX_DEG, le=PHASE_MAX_DEG)]
Seed = Annotated[int, Field(ge=0, lt=SEED_LIMIT)]
EpisodeSteps = Annotated[int, Field(ge=1, le=EPISODE_STEPS_MAX)]
EpisodeStepsOrZero = Annotated[int, Field(ge=0, le=EPISODE_STEPS_MAX)]
Episodes = Annotated[int, Field(ge=1, le=EPISODES_MAX)]
EpisodesOrZero = Annotated[int, Field(ge=0, le=EPISODES_MAX)]
Samples = Annotated[int, Field(ge=2, le=EPISODES_MAX)]  # a search's generation: two samples at least
EnvSteps = Annotated[int, Field(gt=0, le=ENV_STEPS_MAX)]
EnvStepsOrZero = Annotated[int, Field(ge=0, le=ENV_STEPS_MAX)]
Workers = Annotated[int, Field(gt=0, le=WORKERS_MAX)]
