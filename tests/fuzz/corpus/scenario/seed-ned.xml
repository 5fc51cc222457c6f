<scenario name="n"><vehicle file="v.xml"/><earth model="wgs84_nonrotating"/>
<initial_state><latitude>0</latitude><longitude>0</longitude><altitude>0</altitude><velocity_ned unit="m/s">1 2 3</velocity_ned>
<attitude unit="rad"><roll>0</roll><pitch>0</pitch><heading>0</heading></attitude><body_rates unit="rad/s">0 0 0</body_rates></initial_state>
<run><duration unit="h">0</duration><step>1</step><output_interval>1</output_interval></run></scenario>
