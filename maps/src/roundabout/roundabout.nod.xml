<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="RE" x="20.00" y="0.00" type="priority"/>
    <node id="E" x="160.00" y="0.00" type="priority"/>
    <node id="RN" x="0.00" y="20.00" type="priority"/>
    <node id="N" x="0.00" y="160.00" type="priority"/>
    <node id="RW" x="-20.00" y="0.00" type="priority"/>
    <node id="W" x="-160.00" y="0.00" type="priority"/>
    <node id="RS" x="-0.00" y="-20.00" type="priority"/>
    <node id="S" x="-0.00" y="-160.00" type="priority"/>
</nodes>
