<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="J" x="0.00" y="0.00" type="priority"/>
    <node id="W" x="-200.00" y="0.00" type="priority"/>
    <node id="E" x="200.00" y="0.00" type="priority"/>
    <node id="S" x="0.00" y="-150.00" type="priority"/>
</nodes>
