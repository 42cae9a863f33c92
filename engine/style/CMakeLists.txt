# The style module (thesis 3.4.3, 5.1.1-5.1.3): the data model of a style, its parser,
# validator and writer, canonical time, and base motions as clips.
shaker_module(style
  SOURCES style.cc style_lexer.cc style_syntax.cc style_parser.cc base_motion_parser.cc
          key_goal_parser.cc joint_value_rules.cc base_motion_rules.cc key_goal_rules.cc
          style_validator.cc style_writer.cc
          canonical_time.cc base_motion_clip.cc
  DEPS shaker_clip shaker_skeleton shaker_core)
