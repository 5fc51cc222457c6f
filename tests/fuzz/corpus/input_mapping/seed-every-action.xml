<input version="1">
  <device guid="0300000000f000000300000000010000" name="All &amp; every &lt;action&gt;" kind="joystick">
    <axis index="0" action="pitch"/><axis index="1" action="roll"/><axis index="2" action="yaw"/>
    <axis index="3" action="throttle"/><axis index="4" action="mixture"/><axis index="5" action="collective"/>
    <axis index="6" action="brake_left"/><axis index="7" action="brake_right"/>
    <button index="0" action="pitch_down"/><button index="1" action="pitch_up"/><button index="2" action="roll_left"/>
    <button index="3" action="roll_right"/><button index="4" action="yaw_left"/><button index="5" action="yaw_right"/>
    <button index="6" action="centre_controls"/><button index="7" action="throttle_up"/><button index="8" action="throttle_down"/>
    <button index="9" action="mixture_richer"/><button index="10" action="mixture_leaner"/><button index="11" action="collective_up"/>
    <button index="12" action="collective_down"/><button index="13" action="brakes"/><button index="14" action="brake_left"/>
    <button index="15" action="brake_right"/><button index="16" action="parking_brake"/><button index="17" action="flaps_up"/>
    <button index="18" action="flaps_down"/><button index="19" action="trim_up"/><button index="20" action="trim_down"/>
    <button index="21" action="view_next"/><button index="22" action="pause"/><button index="23" action="reset"/>
    <button index="24" action="record"/><button index="25" action="time_faster"/><button index="126" action="time_slower"/>
    <button index="26" action="look_left"/><button index="27" action="look_right"/><button index="28" action="look_up"/>
    <button index="29" action="look_down"/>
    <hat index="127" direction="left" action="roll_left"/>
  </device>
</input>
