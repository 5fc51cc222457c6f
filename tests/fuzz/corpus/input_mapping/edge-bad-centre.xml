<input version="1"><device guid="0300000000f000000300000000010000" kind="joystick"><axis index="0" action="yaw" min="-5" centre="-5" max="5"/></device></input>
