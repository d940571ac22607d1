<!-- Hopper for HopperBulletEnv-v0: the morphology, sizes, joint ranges and friction of PyBullet's
     hopper, in local coordinates. Every body frame sits at the world origin in the reference pose,
     so that the planar root joints pivot at ground level as in PyBullet. Masses follow from the
     capsules (1000 kg/m3). Motor gears are PyBullet's power 0.75 x power_coef 100.
     limited and ctrllimited are explicit, so MuJoCo (with or without autolimits) and our loader
     (PyBullet's rules) read the same limits. -->
<mujoco model="hopper">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <default>
    <joint limited="true" damping="1" armature="1"/>
    <geom type="capsule" friction="0.8 0.1 0.1" contype="1" conaffinity="1" condim="1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <body name="torso">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" fromto="0 0 1.45  0 0 1.05" size="0.05"/>
      <body name="thigh">
        <joint name="thigh_joint" type="hinge" pos="0 0 1.05" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_geom" fromto="0 0 1.05  0 0 0.6" size="0.05"/>
        <body name="leg">
          <joint name="leg_joint" type="hinge" pos="0 0 0.6" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_geom" fromto="0 0 0.6  0 0 0.1" size="0.04"/>
          <body name="foot">
            <joint name="foot_joint" type="hinge" pos="0 0 0.1" axis="0 -1 0" range="-45 45"/>
            <geom name="foot_geom" fromto="-0.13 0 0.1  0.26 0 0.1" size="0.06"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="thigh_joint" gear="75"/>
    <motor joint="leg_joint" gear="75"/>
    <motor joint="foot_joint" gear="75"/>
  </actuator>
</mujoco>
