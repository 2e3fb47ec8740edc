<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="P0" x="0.00" y="0.00" type="priority"/>
    <node id="P1" x="200.00" y="0.00" type="traffic_light" tlType="static"/>
    <node id="P2" x="380.00" y="0.00" type="priority"/>
    <node id="P3" x="520.00" y="0.00" type="priority"/>
    <node id="PN" x="200.00" y="100.00" type="priority"/>
    <node id="PS" x="200.00" y="-100.00" type="priority"/>
</nodes>
