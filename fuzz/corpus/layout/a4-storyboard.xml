<?xml version="1.0" encoding="UTF-8"?>
<!-- A printable storyboard of one take: A4 portrait, five rows a page. -->
<layout name="a4-storyboard" description="A4 portrait storyboard: rows of panels, captions, title header, page footer">
  <page size="A4" orientation="portrait"/>
  <margins top="12mm" right="12mm" bottom="11mm" left="12mm"/>
  <panels height="40mm" max-height="120mm" gutter="3.5mm" row-gutter="4mm" rows="auto"/>
  <floor-map position="header" width="48mm" height="30mm"/>
  <caption height="7.5mm" text="#{panel}  frames {first}–{last}&#10;{timecode}  {time}&#10;{note}"/>
  <header height="9mm">
    <left>{title}</left>
    <right>{file}</right>
  </header>
  <footer height="6mm">
    <center>page {page} of {pages}</center>
  </footer>
</layout>
