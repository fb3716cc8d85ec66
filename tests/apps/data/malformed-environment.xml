<?xml version="1.0" encoding="UTF-8"?>
<environment name="broken">
  <arena width="20" height="20"/>
  <blocks><block type="A" x="1" y="2"></blocks>
</environment>
