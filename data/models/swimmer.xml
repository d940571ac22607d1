<!-- Swimmer for SwimmerBulletEnv-v0: MuJoCo's (Gymnasium's) swimmer. Three capsules of radius 0.1
     and 1 m between end points, joined by two hinges of +-100 degrees, moving in the x-y plane
     (two root slides and a root hinge about z), nothing collides. Masses and principal inertias
     are those MuJoCo computes for a solid capsule at 1000 kg/m3 (cylinder plus two displaced
     hemispheres: mass 35.6047 kg, inertia 0.173835 about the axis, 3.91757 across), so that the
     fluid model sees MuJoCo's inertia boxes. The medium (density 4000, viscosity 0.1) is set by
     the task. Motor gears 150. MuJoCo's joint armature (0.1) is not written: btMultiBody has none.
     limited and ctrllimited are explicit, so MuJoCo (with or without autolimits) and our loader
     (PyBullet's rules) read the same limits. -->
<mujoco model="swimmer">
  <compiler angle="degree" coordinate="local" inertiafromgeom="false"/>
  <default>
    <geom type="capsule" size="0.1" contype="0" conaffinity="0" condim="1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
  </default>
  <worldbody>
    <body name="torso">
      <joint name="slider1" type="slide" axis="1 0 0"/>
      <joint name="slider2" type="slide" axis="0 1 0"/>
      <joint name="free_body_rot" type="hinge" axis="0 0 1"/>
      <geom name="torso_geom" fromto="1.5 0 0  0.5 0 0"/>
      <inertial pos="1 0 0" mass="35.60471674" diaginertia="0.1738347935 3.917566039 3.917566039"/>
      <body name="mid" pos="0.5 0 0">
        <joint name="motor1_rot" axis="0 0 1" limited="true" range="-100 100"/>
        <geom name="mid_geom" fromto="0 0 0  -1 0 0"/>
        <inertial pos="-0.5 0 0" mass="35.60471674" diaginertia="0.1738347935 3.917566039 3.917566039"/>
        <body name="back" pos="-1 0 0">
          <joint name="motor2_rot" axis="0 0 1" limited="true" range="-100 100"/>
          <geom name="back_geom" fromto="0 0 0  -1 0 0"/>
          <inertial pos="-0.5 0 0" mass="35.60471674" diaginertia="0.1738347935 3.917566039 3.917566039"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="motor1_rot"/>
    <motor joint="motor2_rot"/>
  </actuator>
</mujoco>
