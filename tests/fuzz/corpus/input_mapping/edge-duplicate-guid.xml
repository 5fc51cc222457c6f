<input version="1"><device guid="0300000000F000000300000000010000" kind="joystick"/><device guid="0300000000f000000300000000010000" kind="controller"/></input>
