<?xml version="1.0"?>
<visual model="airplane"/>
