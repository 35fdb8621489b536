<?xml version="1.0" encoding="UTF-8"?>
<!-- US Letter, landscape: three wide rows a page, for review on screen and paper. -->
<layout name="letter-landscape" description="US Letter landscape: three rows a page">
  <page size="Letter" orientation="landscape"/>
  <margins all="0.5in"/>
  <panels height="1.65in" max-height="5in" gutter="0.14in" row-gutter="0.16in" rows="auto"/>
  <caption height="0.3in" text="#{panel}  frames {first}–{last}&#10;{timecode}  {time}&#10;{note}"/>
  <floor-map position="header" width="2in" height="1in"/>
  <header height="0.35in">
    <left>{title}</left>
    <right>{file}</right>
  </header>
  <footer height="0.25in">
    <left>dyncomic</left>
    <right>{page} / {pages}</right>
  </footer>
</layout>
