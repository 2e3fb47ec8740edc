<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="C" x="0.00" y="0.00" type="traffic_light" tlType="static"/>
    <node id="N" x="0.00" y="200.00" type="priority"/>
    <node id="E" x="200.00" y="0.00" type="priority"/>
    <node id="S" x="0.00" y="-200.00" type="priority"/>
    <node id="W" x="-200.00" y="0.00" type="priority"/>
</nodes>
