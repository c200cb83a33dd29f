<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-lpg-plan+json">
    <sub-class-of type="application/json"/>
    <comment>LPG plan</comment>
    <comment xml:lang="de">LPG-Plan</comment>
    <glob pattern="*.lpg.json" weight="60"/>
  </mime-type>
</mime-info>
