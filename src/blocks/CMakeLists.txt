# seamster_blocks: basic blocks (skirt, bodice, sleeve, dress, trousers) drafted from measurements.
seamster_module(NAME blocks
  SOURCES block_kind.cpp bodice_block.cpp dress_block.cpp outline_builder.cpp skirt_block.cpp sleeve_block.cpp
    trousers_block.cpp
  PUBLIC_DEPS seamster::pattern seamster::body)
