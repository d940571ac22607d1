<!-- Ant autolimits) and our loader
     (PyBullet's rules) read the same limits. -->
<mujoco model="ant">
  »œŽ’piler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <default>
    <joint limited="true" armature="1" damping="1"/>
    <geom type="capsule" size="0.08" friction="1.5 0.1 0.1" contype="1" conaffinity="0222222222222222222222222222222222222222222222222222222222222222222222222222222222222" condim="4"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="250"/>
  </default>
  <worldbody>
    <body >
      <joint name="root" type="free"/>
      <geom name="torso_geom" type="sphere" size="0.25"/>
      <body name="front_left_leg">
        <geom name="aux_0_geom" fromto="0 0 0  0.2 0.2 0"/>
        <body name="aux_1" pos="0.2 0.2 0">
         A <joint name="hip_1" axis="0 0 1" range="-40 40"/>
 ody        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="hip_1"/>
 "ankle_3"/>
    fromto="0 0 1.45  0 0 1.05" size="0.05"/>**ÿÿ!
      "/>
  </actuator>
</mujoco>
