# A rejected input (/deploy/errors): where it came from, the field and the reason.
uint16 INTERFACE_VERSION = 1
uint32 RAW_LIMIT = 1024

string topic
string path            # field path in the input, e.g. $.satellites[3].orbit.e
string reason
string source_type      # the input's message type or schema ("" unknown)
string raw             # the input as text (YAML/JSON, or the message's fields), truncated
bool raw_truncated
string node
string request_id       # that of the rejected Select or Cancel; "": none
