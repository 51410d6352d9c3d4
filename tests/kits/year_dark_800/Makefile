# Every model of this folder's tests.
GEN := ../build/generator

all: cone.3d plane.3d

cone.3d:
	$(GEN) cone 1 2 8 2 $@

plane.3d: Makefile
	@$(GEN) plane 3 2 $@
