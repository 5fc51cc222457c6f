<input version="1"><device guid="0300000000f000000300000000010000" kind="joystick"><axis index="0" action="roll" dead_zone="inf" expo="-0" min="0x10" max=" 5"/></device></input>
