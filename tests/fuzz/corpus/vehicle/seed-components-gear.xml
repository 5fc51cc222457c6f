<vehicle name="gear">
  <mass_properties><element name="a"><mass>1000</mass><cm>0 0 0</cm><inertia><ixx>1300</ixx><iyy>1800</iyy><izz>2700</izz></inertia></element></mass_properties>
  <landing_gear>
    <leg name="nose">
      <attachment>1.2 0 0.5</attachment><contact>1.2 0 1</contact>
      <spring unit="lbf/ft">1800</spring><damping unit="lbf*s/ft">600</damping>
      <rebound_damping unit="N*s/m">5000</rebound_damping><max_steer unit="deg">10</max_steer>
      <friction surface="tarmac" wet="false"/>
    </leg>
    <leg name="main">
      <attachment>-0.4 -1.1 0.4</attachment><contact>-0.4 -1.1 0.9</contact>
      <spring>78810</spring><damping>23350</damping>
      <friction><static>0.8</static><kinetic>0.6</kinetic><rolling>0.02</rolling></friction>
      <brake group="left"><max_fraction>0.8</max_fraction></brake>
      <breakaway unit="cm">2</breakaway><bristle_damping_ratio>0.5</bristle_damping_ratio><stick_speed>0.1</stick_speed>
    </leg>
  </landing_gear>
</vehicle>
