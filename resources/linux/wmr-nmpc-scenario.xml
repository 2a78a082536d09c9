<?xml version="1.0" encoding="UTF-8"?>
<!-- The MIME type of WMR-NMPC Lab's scenario files (docs/scenario-format.md): JSON, named
     NAME.wmr.json; the longer glob wins over *.json, so a desktop opens them with the app. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-wmr-nmpc-scenario+json">
    <comment>WMR-NMPC Lab scenario</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-json"/>
    <glob pattern="*.wmr.json" weight="60"/>
  </mime-type>
</mime-info>
