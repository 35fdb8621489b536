<?xml version="1.0" encoding="UTF-8"?>
<!-- Manga order on a JIS B5 page (182 × 257 mm, the size of manga magazines):
     panels read right to left, top to bottom, and travel reads right to left
     too; captions carry the panel number and timecode. -->
<layout name="manga" description="B5 manga page: panels right to left, top to bottom">
  <page width="182mm" height="257mm" reading="rtl"/>
  <margins top="14mm" right="13mm" bottom="13mm" left="13mm"/>
  <panels height="38mm" max-height="90mm" gutter="3mm" row-gutter="4mm" rows="auto"/>
  <caption height="7.5mm" text="#{panel}  frames {first}–{last}&#10;{timecode}  {time}&#10;{note}"/>
  <header height="8mm">
    <right>{title}</right>
    <left>{file}</left>
  </header>
  <footer height="6mm">
    <center>{page} / {pages}</center>
  </footer>
</layout>
