# fastddsgen -typeobject makes every constructor of every generated type call registercontimoTypes():
# not thread-safe (two threads constructing samples crash in TypeObjectFactory) and a cost on the hot path.
# Drop those calls; contimo::idl::register_type_objects() registers once, before any entity exists.
file(READ ${FILE} text)
string(REPLACE "    registercontimoTypes();\n" "" text "${text}")
file(WRITE ${FILE} "${text}")
