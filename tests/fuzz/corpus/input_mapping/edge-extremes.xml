<input version="1">
  <device guid="ffffffffffffffffffffffffffffffff" name="" kind="joystick">
    <axis index="127" action="roll" dead_zone="0.9" expo="1" min="-32768" centre="-32767" max="-32766"/>
    <axis index="0" action="throttle" dead_zone="0.9" expo="1e-300" min="32766" centre="-32768" max="32767"/>
    <axis index="1" action="pitch" dead_zone="4.9e-324" expo="0.99999999999999989" min="-1" centre="0" max="1"/>
  </device>
  <device guid="00000000000000000000000000000000" kind="controller"/>
</input>
