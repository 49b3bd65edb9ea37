"""Recorded message bytes -> the document's JSON text, whatever the message type.

A std_msgs/msg/String holds the JSON document itself (the recordings made before the typed
interface). A deploy_planner_msgs message is decoded with the definition the bag stores
(mcap-ros2-support builds the type from it, so a bag of an older interface version reads
without that version installed) and written as its document's canonical JSON
(:func:`msg_adapters.typed.document_text`). Any other type, or bytes that do not decode,
give a text that no decoder accepts, with the reason in it.
"""
from __future__ import annotations

from typing import Callable, Dict, Optional, Tuple

from ._cdr import TYPE_NAME, message_text

class MessageDecoder:
    """``decoder(schema_name, schema_text, data, encoding="ros2msg") -> text``, caching one
    decoder per schema; never raises (what cannot be read is a text saying why)."""

    def __init__(self):
        self._cache: Dict[Tuple[str, bytes, str], Callable[[bytes], str]] = {}

    def __call__(self, schema_name: Optional[str], schema_data: bytes, data: bytes,
                 encoding: str = "ros2msg") -> str:
        key = (schema_name or TYPE_NAME, bytes(schema_data or b""), encoding or "")
        fn = self._cache.get(key)
        if fn is None:
            fn = self._cache[key] = self._make(*key)
        return fn(data)

    @staticmethod
    def _make(name: str, schema_data: bytes, encoding: str) -> Callable[[bytes], str]:
        if name == TYPE_NAME:
            return message_text
        from msg_adapters.typed import DOCUMENT_OF

        document = DOCUMENT_OF.get(name)
        if document is None:
            return lambda data: f"(a {name} message: not a deploy_planner document)"
        if encoding != "ros2msg" or not schema_data:
            return lambda data: (f"(a {name} message whose definition this reader cannot use: "
                                 f"encoding {encoding!r}, {len(schema_data)} bytes)")
        from mcap.records import Schema
        from mcap_ros2.decoder import DecoderFactory

        from msg_adapters.typed import document_text, fields_text

        try:
            decode = DecoderFactory().decoder_for("cdr", Schema(id=0, name=name, encoding="ros2msg",
                                                                data=schema_data))
        except Exception as exc:  # noqa: BLE001 - a definition that does not parse
            reason = f"(a {name} message whose definition does not parse: {type(exc).__name__}: {exc})"
            return lambda data: reason

        def text(data: bytes) -> str:
            try:
                obj = decode(bytes(data))
            except Exception as exc:  # noqa: BLE001 - a malformed record is reported, not raised
                return f"(a {name} message that does not decode: {type(exc).__name__}: {exc})"
            try:
                return document_text(obj, document)
            except Exception:  # noqa: BLE001 - a definition without today's fields (another version)
                try:
                    return fields_text(obj)
                except Exception as exc:  # noqa: BLE001
                    return f"(a {name} message that cannot be written: {type(exc).__name__}: {exc})"

        return text
