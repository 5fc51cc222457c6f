<input version="1"><device guid="0300000000f000000300000000010000" name="tab	and&#13;cr&#10;lf" kind="joystick"/></input>
