# lessons.mk - included by the Makefile: embed lessons/*.lesson in liblessons.a.
# The embed tool is built with the host compiler (no sanitizer: it runs at build time).

HOST_CC       ?= $(CC)
LESSON_FILES  := $(sort $(wildcard lessons/*.lesson))
LESSON_EMBED  := $(BUILD)/lessons/tools/embed
LESSON_GEN_C  := $(BUILD)/gen/lessons_data.c
LESSON_GEN_O  := $(BUILD)/gen/lessons_data.o

$(LESSON_EMBED): lessons/tools/embed.c
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  HOSTCC  $<")
	$(Q)$(HOST_CC) -std=c11 -O2 -o $@ $<

$(LESSON_GEN_C): $(LESSON_EMBED) $(LESSON_FILES) lessons/lessons.mk
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  EMBED   $(words $(LESSON_FILES)) lessons")
	$(Q)$(LESSON_EMBED) $@ $(LESSON_FILES)

$(LESSON_GEN_O): $(LESSON_GEN_C)
	@$(if $(V),,echo "  CC      $<")
	$(Q)$(CC) $(ALL_CFLAGS) -c $< -o $@

GEN_LESSONS_OBJ += $(LESSON_GEN_O)
