<!--
  skidpad's physical robot: a differential-drive "unicycle" of the paper (two fixed driven
  wheels on one axle and a passive support), for MuJoCo 2.2.2.

  Frames (model.md): the world's z is up; heading theta = 0 drives along world +y. The
  chassis frame is the robot's body frame: x = lateral e_t (to the right of the heading),
  y = longitudinal e_l (forward), z up. Its origin is N, the middle of the axle.

  Geometry (the paper, Section IV): wheel radius r = 0.35 m; wheel spacing 1.0 m
  (RobotParams::track, the paper's "length between the two fixed wheels"), so each wheel is
  0.5 m from N; the tracked point M is d = 0.2 m ahead of N (the plant moves site M to the
  scenario's robot.d).

  Masses and inertias (total 30 kg = RobotParams::m; the plant rescales the chassis to the
  scenario's robot.m):
    chassis  26 kg, a 0.8 x 1.0 x 0.2 m box: Ixx = 26 (1.0^2 + 0.2^2) / 12 = 2.2533,
             Iyy = 26 (0.8^2 + 0.2^2) / 12 = 1.4733, Izz = 26 (0.8^2 + 1.0^2) / 12 = 3.5533
             kg m^2 about its centre of mass, which sits 0.2308 m ahead of N, so that the
             whole robot's centre of mass is at M (26 * 0.2308 = 30 * 0.2), as the paper
             has it; and 0.1 m below the axle (batteries slung low): the robot's centre of
             mass is 0.263 m above the ground, and it would lift its caster only above
             g * 0.2 / 0.263 = 7.5 m/s^2 of forward acceleration, beyond what the torque
             limit (20 N m per wheel: 2 * 20 / 0.35 / 30.6 = 3.7 m/s^2) can produce.
    wheels   2 kg each, solid discs 0.06 m wide: axial 0.5 * 2 * 0.35^2 = 0.1225,
             diametral 2 (3 * 0.35^2 + 0.06^2) / 12 = 0.06185 kg m^2; plus a rotor
             armature of 0.01 kg m^2 on each wheel joint.
    whole robot about the vertical through N: 3.5533 + 26 * 0.2308^2 + 2 (0.06185 + 2 * 0.5^2)
             = 6.062 kg m^2.

  Wheels: each is seen as a 0.06 m wide cylinder ("*_tyre", no collision) but touches the
  ground as a sphere of the same radius ("*_wheel", collision group 3, hidden by default),
  i.e. as a knife-edge wheel with one contact point. MuJoCo gives an upright cylinder two
  contacts, one at each rim edge; yawing about N makes the two edges roll at different
  speeds on one rigid rim, so one of them scrubs, and the pair resists yaw with up to
  mu N w / 2 per wheel (at mu = 0.8 and 102 N a wheel, 2.4 N m each; measured with such
  cylinders, a commanded yaw acceleration of 0.95 rad/s^2 came out as 0.21). That scrub
  torque is an artefact of the
  two-point rigid rim, not a tyre; with the sphere the realised accelerations match the
  nominal model to 0.03 m/s^2. Turning torsional friction on (mujoco.mu_torsional > 0,
  condim 4) models a tyre's scrub explicitly when wanted.

  Caster: a frictionless ball rather than a swivel wheel. A swivel wheel's side force depends
  on its swivel angle and trail (shimmy, a transient flip whenever the robot reverses) and
  adds a joint and a third rolling contact, i.e. a third source of slip that is neither the
  paper's model nor the thing under test. An ideal ball transfer carries only a normal force,
  so every horizontal force on the robot comes from the two driven wheels, as in the
  paper's model. A frictionless sphere needs condim="1" AND a priority above the floor's:
  at equal priority MuJoCo combines condim by max and the floor's condim 3 would win.

  Contact priorities: wheels 2 > caster 1 > floor 0, so the wheel's own friction, solref and
  solimp decide at the wheel contacts (at equal priority MuJoCo takes the element-wise max of
  the frictions: a low-friction floor under default wheels is not ice). The plant writes
  the wheels' friction before every step from the scenario's friction map.

  Solver: elliptic cone with impratio 10 (the plant applies the scenario's choice). Soft
  contacts creep even deep inside the friction cone; on a 10 degree slope at mu = 1 the
  measured sideways creep was 1.13 mm/s (pyramidal), 0.73 (elliptic), 0.10 (elliptic,
  impratio 10), so this is the default that best makes "no slip" mean no slip.
-->
<mujoco model="skidpad_unicycle">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10"/>
  <size nconmax="20" njmax="120"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.42 0.45 0.48"
             rgb2="0.36 0.39 0.42" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 20" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" priority="0"/>

    <body name="chassis" pos="0 0 0.35">
      <freejoint name="root"/>
      <inertial pos="0 0.2308 -0.1" mass="26" diaginertia="2.2533 1.4733 3.5533"/>
      <!-- The chassis box is only seen; the wheels and the caster carry the robot. -->
      <geom name="body" type="box" pos="0 0.2 0" size="0.4 0.5 0.1" rgba="0.85 0.35 0.1 1"
            contype="0" conaffinity="0"/>
      <!-- Ball caster: centre 0.65 m ahead of N, touching the ground at rest height. -->
      <geom name="caster" type="sphere" pos="0 0.65 -0.25" size="0.1" condim="1"
            priority="1" rgba="0.2 0.2 0.2 1"/>
      <site name="N" pos="0 0 0" size="0.03" rgba="0 0 1 1"/>
      <site name="M" pos="0 0.2 0" size="0.03" rgba="1 0 0 1"/>
      <!-- The position-fix antenna (GNSS) or mocap marker: 0.3 m above N, hidden (group 5). -->
      <site name="antenna" pos="0 0 0.3" size="0.02" group="5" rgba="0 1 0 1"/>

      <!-- Hinge axis -x: a positive wheel speed rolls the robot forward (+y of the body). -->
      <body name="left_wheel" pos="-0.5 0 0">
        <joint name="left_wheel" type="hinge" axis="-1 0 0" damping="0.01" armature="0.01"/>
        <inertial pos="0 0 0" mass="2" diaginertia="0.1225 0.06185 0.06185"/>
        <geom name="left_wheel" type="sphere" size="0.35" priority="2" friction="0.8 0 0"
              group="3" rgba="0.1 0.1 0.1 0.3"/>
        <geom name="left_tyre" type="cylinder" size="0.35 0.03" zaxis="1 0 0" contype="0"
              conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="right_wheel" pos="0.5 0 0">
        <joint name="right_wheel" type="hinge" axis="-1 0 0" damping="0.01" armature="0.01"/>
        <inertial pos="0 0 0" mass="2" diaginertia="0.1225 0.06185 0.06185"/>
        <geom name="right_wheel" type="sphere" size="0.35" priority="2" friction="0.8 0 0"
              group="3" rgba="0.1 0.1 0.1 0.3"/>
        <geom name="right_tyre" type="cylinder" size="0.35 0.03" zaxis="1 0 0" contype="0"
              conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="left_motor" joint="left_wheel" gear="1" ctrlrange="-20 20" forcerange="-20 20"/>
    <motor name="right_motor" joint="right_wheel" gear="1" ctrlrange="-20 20"
           forcerange="-20 20"/>
  </actuator>

  <sensor>
    <framepos name="M_pos" objtype="site" objname="M"/>
    <framequat name="M_quat" objtype="site" objname="M"/>
    <velocimeter name="N_vel" site="N"/>
    <gyro name="N_gyro" site="N"/>
    <jointvel name="left_omega" joint="left_wheel"/>
    <jointvel name="right_omega" joint="right_wheel"/>
    <!-- A real robot's sensors (sensors.profile lab, field; noise in code): the IMU at N
         (N_gyro and this accelerometer), the wheel encoders' angles, the fix site's pose. -->
    <accelerometer name="N_acc" site="N"/>
    <jointpos name="left_angle" joint="left_wheel"/>
    <jointpos name="right_angle" joint="right_wheel"/>
    <framepos name="antenna_pos" objtype="site" objname="antenna"/>
    <framequat name="antenna_quat" objtype="site" objname="antenna"/>
  </sensor>
</mujoco>
