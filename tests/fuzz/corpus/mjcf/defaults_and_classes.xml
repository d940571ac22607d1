<mujoco model="seed">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <default>
    <joint limited="true" armature="1" damping="1"/>
    <geom friction="0.8 0.1 0.1" contype="1" conaffinity="0"/>
    <default class="leg"><geom size="0.05"/></default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="40 40 40"/>
    <body name="torso" pos="0 0 1" euler="0 10 0">
      <joint name="root" type="free"/>
      <geom name="torso_geom" type="capsule" fromto="0 0 0 0.5 0 0" size="0.1"/>
      <body name="leg" pos="0.5 0 0" childclass="leg">
        <joint name="hip" type="hinge" axis="0 1 0" range="-30 30"/>
        <geom type="box" size="0.1 0.1 0.2"/>
        <inertial pos="0 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>
        <body name="foot" pos="0 0 -0.4" axisangle="0 0 1 90">
          <joint name="ankle" type="slide" axis="0 0 1" range="-0.1 0.1"/>
          <geom type="sphere" size="0.08"/>
          <geom type="cylinder" size="0.05 0.1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="hip" gear="100" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="ankle" gear="50"/>
  </actuator>
</mujoco>
