shaker_module(script
  SOURCES actor.cc script.cc director.cc action_words.cc script_edits.cc resynthesis.cc layer.cc
          layer_placement.cc layer_handback.cc hold_placement.cc tweak.cc tweak_cleanup.cc
  DEPS shaker_motion shaker_ik shaker_style shaker_clip shaker_skeleton)
