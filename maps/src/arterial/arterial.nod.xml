<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="W" x="0.00" y="0.00" type="priority"/>
    <node id="E" x="1000.00" y="0.00" type="priority"/>
    <node id="J1" x="250.00" y="0.00" type="traffic_light" tlType="static"/>
    <node id="J2" x="500.00" y="0.00" type="traffic_light" tlType="static"/>
    <node id="J3" x="750.00" y="0.00" type="traffic_light" tlType="static"/>
    <node id="N1" x="250.00" y="110.00" type="priority"/>
    <node id="S1" x="250.00" y="-110.00" type="priority"/>
    <node id="N2" x="500.00" y="110.00" type="priority"/>
    <node id="S2" x="500.00" y="-110.00" type="priority"/>
    <node id="S3" x="750.00" y="-110.00" type="priority"/>
</nodes>
