<?xml version="1.0" encoding="UTF-8"?>
<input version="1">
    <device guid="030000006d04000015c2000010010000" name="Logitech Extreme 3D" kind="joystick">
        <axis index="0" action="roll" invert="false" dead_zone="0.05" expo="0.3" min="-32768" centre="0" max="32767"/>
        <axis index="1" action="pitch" invert="true" dead_zone="0.07" expo="0.35" min="-31000" centre="250" max="32100"/>
        <axis index="2" action="throttle" invert="true" dead_zone="0" expo="0" min="-32768" centre="0" max="32767"/>
        <axis index="3" action="yaw" invert="false" dead_zone="0.05" expo="0.3" min="-32768" centre="0" max="32767"/>
        <button index="0" action="brakes"/>
        <button index="1" action="view_next"/>
        <hat index="0" direction="up" action="trim_down"/>
        <hat index="0" direction="down" action="trim_up"/>
        <hat index="0" direction="left" action="flaps_up"/>
        <hat index="0" direction="right" action="flaps_down"/>
    </device>
    <device guid="030000005e0400008e02000014010000" name="Xbox 360 Controller" kind="controller">
        <axis name="leftx" action="roll" invert="false" dead_zone="0.1" expo="0.3" min="-32768" centre="0" max="32767"/>
        <axis name="lefty" action="pitch" dead_zone="0.1" expo="0.3"/>
        <axis name="rightx" action="yaw" dead_zone="0.1" expo="0.3"/>
        <axis name="lefttrigger" action="brake_left" dead_zone="0.1" min="0"/>
        <axis name="righttrigger" action="brake_right" dead_zone="0.1" min="0"/>
        <button name="a" action="throttle_down"/>
        <button name="y" action="throttle_up"/>
        <button name="b" action="brakes"/>
        <button name="x" action="parking_brake"/>
        <button name="leftshoulder" action="flaps_up"/>
        <button name="rightshoulder" action="flaps_down"/>
        <button name="dpup" action="trim_down"/>
        <button name="dpdown" action="trim_up"/>
        <button name="dpleft" action="view_next"/>
        <button name="start" action="pause"/>
        <button name="back" action="reset"/>
    </device>
    <device guid="EEEEEEEEEEEEEEEEEEEEEEEEEEEEEEEE" kind="joystick">
        <axis index="0" action="throttle" invert="true"/>
        <axis index="1" action="mixture" invert="true"/>
        <axis index="2" action="collective" invert="true"/>
        <button index="0" action="flaps_up"/>
        <button index="1" action="flaps_down"/>
    </device>
</input>
