@echo off
rem The box of test 1.2 (the comment in the XML is out of date).
set GEN=..\build\Release\generator.exe
%GEN% box 2 ^
  2 box.3d
