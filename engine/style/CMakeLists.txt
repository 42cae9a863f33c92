# The style module (style files: data model, parser, validator, writer). See engine/README.md.
