<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="C" x="0.00" y="0.00" type="traffic_light" tlType="static"/>
    <node id="N" x="70.00" y="220.00" type="priority"/>
    <node id="E" x="240.00" y="0.00" type="priority"/>
    <node id="S" x="0.00" y="-230.00" type="priority"/>
    <node id="W" x="-230.00" y="-30.00" type="priority"/>
</nodes>
