#!/usr/bin/env python3
"""Generates the layer's command capture from the Vulkan registry (vk.xml).

For every vkCmd* entry point of core Vulkan and of every non-platform, non-provisional
extension the installed headers define, it emits:
  * one small struct per command (CmdDraw, CmdBeginRendering, ...) holding a deep copy of
    the parameters, allocated from the command buffer's arena;
  * a capture function (the layer's implementation of the entry point) that records it;
  * a replay handler that re-issues it to the next layer / driver;
  * deep-copy functions for every struct reachable from a command's parameters, including
    every struct that can extend their pNext chains;
  * the X-macro lists and lookup tables the hand-written layer code uses.

Commands whose parameters cannot be deep-copied generically (host pointers in unions,
pointers without length, video std structs, ...) are not captured; the extensions that
bring them are listed in kExtensionsWithUncapturedCommands so the layer hides them from
the application instead of letting their commands bypass capture.

Hand-written pieces the generated code calls (see layer/capture/special_commands.h):
  deep-copy of VkWriteDescriptorSet (which pointer is valid depends on descriptorType),
  capture of vkCmdPushDescriptorSetWithTemplateKHR (data layout comes from the template),
  replay of commands whose replay differs from a plain re-issue (secondary execution,
  render pass begin with secondary contents).

The layer's own commands (LAYER_ONLY_COMMANDS, from include/vulkan/vk_pomegranate_parallel_api.h)
get a struct, a capture function and a replay that does nothing: the layer resolves them
at submit, the driver never sees them. Their entry points are listed by hand in
layer/dispatch/entry_points.h, because they exist only when the app enables the extension.
"""
import argparse
import re
import sys
import xml.etree.ElementTree as ET

# Parameters whose length the registry gives as a formula instead of a member name.
LEN_OVERRIDES = {
    ("vkCmdSetSampleMaskEXT", "pSampleMask"): "((static_cast<uint32_t>(samples) + 31u) / 32u)",
}
# Structs whose deep copy is written by hand.
CUSTOM_STRUCT_COPY = {"VkWriteDescriptorSet"}
# Commands captured by hand-written functions.
CUSTOM_CAPTURE = {"vkCmdPushDescriptorSetWithTemplateKHR"}
# Members the layer adds to a command's struct, filled by its hand-written capture.
EXTRA_MEMBERS = {
    "vkCmdPushDescriptorSetWithTemplateKHR": [
        "// The same push as descriptor writes, decoded from the template's entries at capture",
        "// (not in the list; null when the template is not for the graphics bind point or holds",
        "// acceleration structures): what the planner hands to the machine's compute stages.",
        "const struct CmdPushDescriptorSetKHR* as_writes;",
    ],
}
# Commands replayed by hand-written handlers.
CUSTOM_REPLAY = {
    "vkCmdExecuteCommands", "vkCmdBeginRenderPass", "vkCmdBeginRenderPass2",
    "vkCmdNextSubpass", "vkCmdNextSubpass2", "vkCmdBeginRendering", "vkCmdPushConstants",
}
# Commands of VK_POMEGRANATE_parallel_api, implemented by the layer alone: name -> its
# parameters after the command buffer, as (type, name). Never replayed to the driver.
LAYER_ONLY_COMMANDS = {
    "vkCmdGraphicsBarrierPOM": [("VkGraphicsBarrierPOM", "barrier")],
    "vkCmdGraphicsSemaphorePPOM": [("VkGraphicsSemaphorePOM", "semaphore")],
    "vkCmdGraphicsSemaphoreVPOM": [("VkGraphicsSemaphorePOM", "semaphore")],
}
PLAIN_C_TYPES = {
    "void", "char", "float", "double", "int", "uint8_t", "uint16_t", "uint32_t", "uint64_t",
    "int8_t", "int16_t", "int32_t", "int64_t", "size_t",
}


class Decl:
    """One parameter or struct member, parsed from its registry element."""

    def __init__(self, elem):
        parts = [elem.text or ""]
        self.type = None
        self.name = None
        name_index = None
        for child in elem:
            if child.tag == "comment":
                parts.append(child.tail or "")
                continue
            if child.tag == "type":
                self.type = child.text
            elif child.tag == "name":
                self.name = child.text
                parts.append(child.text or "")
                name_index = len(parts)
                parts.append(child.tail or "")
                continue
            parts.append((child.text or "") + (child.tail or ""))
        text = "".join(parts)
        self.text = " ".join(text.split())
        before_name = "".join(parts[:name_index - 1]) if name_index else text
        after_name = "".join(parts[name_index:]) if name_index else ""
        m = re.search(r"\[([^\]]+)\]", after_name)
        self.array = m.group(1).strip() if m else None
        self.bitfield = ":" in after_name
        self.pointers = before_name.count("*")
        self.is_const = before_name.strip().startswith("const")
        self.len = elem.get("len")
        self.optional = elem.get("optional", "")
        self.stride = elem.get("stride")
        self.values = elem.get("values")

    def c_field(self):
        """Declaration of this item as a field of a command struct."""
        base = ("const " if self.is_const and self.pointers else "") + self.type + "*" * self.pointers
        if self.array:
            return f"{self.type} {self.name}[{self.array}]"
        return f"{base} {self.name}"

    def c_param(self):
        return self.text.replace(" [", "[")


class Registry:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.types = {}
        self.aliases = {}
        for t in root.find("types"):
            if t.tag != "type":
                continue
            name = t.get("name") or (t.find("name").text if t.find("name") is not None else None)
            if not name:
                continue
            if t.get("alias"):
                self.aliases[name] = t.get("alias")
                continue
            self.types[name] = t
        self.commands = {}
        self.command_aliases = {}
        for c in root.find("commands"):
            if c.get("alias"):
                self.command_aliases[c.get("name")] = c.get("alias")
                continue
            if c.get("api") and "vulkan" not in c.get("api").split(","):
                continue
            proto = c.find("proto")
            name = proto.find("name").text
            self.commands[name] = [Decl(p) for p in c.findall("param")
                                   if not p.get("api") or "vulkan" in p.get("api").split(",")]
        # Which commands and types the installed headers define unconditionally.
        self.enabled_types = set()
        self.enabled_commands = {}  # command name -> extension (None for core)
        self.extension_commands = {}
        for f in root.findall("feature"):
            if "vulkan" not in f.get("api", "").split(","):
                continue
            self._collect(f, None)
        for e in root.find("extensions"):
            if "vulkan" not in e.get("supported", "").split(","):
                continue
            if e.get("platform") or e.get("provisional") == "true":
                continue
            self._collect(e, e.get("name"))

    def _collect(self, elem, ext):
        for req in elem.findall("require"):
            if req.get("api") and "vulkan" not in req.get("api").split(","):
                continue
            for t in req.findall("type"):
                self.enabled_types.add(self.resolve_type(t.get("name")))
            for c in req.findall("command"):
                name = c.get("name")
                if ext:
                    self.extension_commands.setdefault(ext, set()).add(name)
                self.enabled_commands.setdefault(name, ext)

    def resolve_type(self, name):
        while name in self.aliases:
            name = self.aliases[name]
        return name

    def resolve_command(self, name):
        while name in self.command_aliases:
            name = self.command_aliases[name]
        return name

    def category(self, name):
        t = self.types.get(self.resolve_type(name))
        return t.get("category") if t is not None else None

    def members(self, name):
        t = self.types[self.resolve_type(name)]
        return [Decl(m) for m in t.findall("member")
                if not m.get("api") or "vulkan" in m.get("api").split(",")]


class Analysis:
    """Decides what can be deep-copied and which structs need a deep-copy function."""

    def __init__(self, reg):
        self.reg = reg
        self.struct_ok = {}
        self.struct_reason = {}
        self.needs_deep = {}
        self.extenders = {}
        for name, t in reg.types.items():
            if t.get("category") not in ("struct", "union") or name not in reg.enabled_types:
                continue
            for base in (t.get("structextends") or "").split(","):
                if base:
                    self.extenders.setdefault(reg.resolve_type(base), []).append(name)

    def plain(self, tname):
        if tname in PLAIN_C_TYPES:
            return True
        cat = self.reg.category(tname)
        return cat in ("basetype", "bitmask", "enum", "handle", "funcpointer")

    def value_reason(self, tname):
        """None if a value (or pointee) of type `tname` can be copied, else a reason."""
        if self.plain(tname):
            return None
        if self.reg.category(tname) in ("struct", "union"):
            if not self.struct_handleable(tname):
                return f"{tname}: {self.struct_reason.get(tname)}"
            if self.reg.category(tname) == "union" and self.needs_deep.get(tname):
                return f"union {tname} holds pointers"
            return None
        return f"unknown type {tname}"

    def item_reason(self, d, owner_is_struct, len_expr):
        """None if `d` can be copied, else a reason."""
        tname = self.reg.resolve_type(d.type)
        if d.name == "pNext" and owner_is_struct:
            return None
        if d.pointers == 0:
            return self.value_reason(tname)
        if d.pointers > 1:
            return f"{d.name}: pointer to pointer"
        if d.len and "null-terminated" in d.len:
            return None if d.len == "null-terminated" and tname == "char" else f"{d.name}: len {d.len}"
        if len_expr is None and d.len:
            return f"{d.name}: len {d.len}"
        if tname == "void":
            return None if len_expr else f"{d.name}: void pointer without length"
        return self.value_reason(tname)

    def member_len_expr(self, struct, d):
        if not d.len or d.len == "null-terminated":
            return "1" if not d.len else None
        names = {m.name for m in self.reg.members(struct)}
        if d.len in names:
            return f"s.{d.len}"
        return None

    def struct_handleable(self, name):
        name = self.reg.resolve_type(name)
        if name in self.struct_ok:
            return self.struct_ok[name]
        self.struct_ok[name] = True  # optimistic for recursive types
        if name in CUSTOM_STRUCT_COPY:
            self.needs_deep[name] = True
            return True
        deep = False
        for m in self.reg.members(name):
            if m.bitfield:
                continue
            reason = self.item_reason(m, True, self.member_len_expr(name, m) if m.pointers else None)
            if reason:
                self.struct_ok[name] = False
                self.struct_reason[name] = reason
                return False
            tname = self.reg.resolve_type(m.type)
            if m.pointers or m.name == "pNext":
                deep = True
            elif self.reg.category(tname) in ("struct", "union") and self.needs_deep.get(tname):
                deep = True
        self.needs_deep[name] = deep
        return True


def cmd_struct_name(cmd):
    return cmd[2:]  # vkCmdDraw -> CmdDraw


class Generator:
    def __init__(self, reg):
        self.reg = reg
        self.an = Analysis(reg)
        self.captured = []      # canonical command names
        self.uncaptured = {}    # command -> reason
        self.aliases = {}       # canonical -> [alias names]
        self.deep_structs = []  # structs needing deep-copy functions, in discovery order
        self.chain_structs = []  # structs that may appear in a captured pNext chain

    def param_len_expr(self, cmd, d, params):
        if (cmd, d.name) in LEN_OVERRIDES:
            return LEN_OVERRIDES[(cmd, d.name)]
        if not d.len:
            return None
        if d.len in {p.name for p in params}:
            return d.len
        return None

    def analyse(self):
        for name in sorted(self.reg.enabled_commands):
            canonical = self.reg.resolve_command(name)
            if not canonical.startswith("vkCmd"):
                continue
            if canonical != name:
                self.aliases.setdefault(canonical, []).append(name)
                continue
            params = self.reg.commands[canonical]
            if params[0].type != "VkCommandBuffer":
                continue
            reason = None
            if canonical not in CUSTOM_CAPTURE:
                for p in params[1:]:
                    if p.pointers and not p.is_const:
                        reason = f"{p.name}: output pointer"
                        break
                    reason = self.an.item_reason(p, False, self.param_len_expr(canonical, p, params)
                                                 if p.pointers and p.len else ("1" if p.pointers else None))
                    if reason:
                        break
            if reason:
                self.uncaptured[canonical] = reason
            else:
                self.captured.append(canonical)
        for alias_list in self.aliases.values():
            alias_list.sort()
        # Structs reachable from captured commands, with every pNext extender.
        todo = []
        for cmd in self.captured:
            for p in self.reg.commands[cmd][1:]:
                todo.append(self.reg.resolve_type(p.type))
        seen = set()
        while todo:
            t = todo.pop(0)
            if t in seen or self.reg.category(t) not in ("struct", "union"):
                continue
            if not self.an.struct_handleable(t):
                continue
            seen.add(t)
            if self.an.needs_deep.get(t):
                self.deep_structs.append(t)
            has_pnext = False
            if t not in CUSTOM_STRUCT_COPY:
                for m in self.reg.members(t):
                    todo.append(self.reg.resolve_type(m.type))
                    has_pnext |= m.name == "pNext"
            else:
                has_pnext = True
                for m in self.reg.members(t):
                    todo.append(self.reg.resolve_type(m.type))
            if has_pnext:
                for ext in self.an.extenders.get(t, []):
                    todo.append(ext)
                    if ext not in self.chain_structs and self.an.struct_handleable(ext):
                        self.chain_structs.append(ext)

    def stype_of(self, struct):
        for m in self.reg.members(struct):
            if m.name == "sType" and m.values:
                return m.values
        return None

    # ---- emission ----
    def header(self):
        out = ["// Generated by layer/codegen/gen_commands.py from vk.xml. Do not edit.",
               "// One struct per captured Vulkan command; see the generator for what is captured.",
               "#pragma once", "", "#include <vulkan/vulkan.h>", "#include <vulkan/vk_pomegranate_parallel_api.h>", "",
               "#include <cstddef>", "#include <cstdint>", "",
               '#include "capture/command_arena.h"', "", "namespace pom {", ""]
        out.append("enum class CmdType : uint16_t {")
        for c in self.captured + list(LAYER_ONLY_COMMANDS):
            out.append(f"  {cmd_struct_name(c)},")
        out += ["};", "", "struct CommandHeader {", "  CommandHeader* next;", "  CmdType type;", "};", ""]
        for c in self.captured:
            s = cmd_struct_name(c)
            out.append(f"struct {s} : CommandHeader {{")
            out.append(f"  static constexpr CmdType kType = CmdType::{s};")
            for p in self.reg.commands[c][1:]:
                out.append(f"  {p.c_field()};")
            for line in EXTRA_MEMBERS.get(c, []):
                out.append(f"  {line}")
            out.append("};")
        out.append("// The layer's own commands (VK_POMEGRANATE_parallel_api): captured, never replayed.")
        for c, params in LAYER_ONLY_COMMANDS.items():
            s = cmd_struct_name(c)
            out.append(f"struct {s} : CommandHeader {{")
            out.append(f"  static constexpr CmdType kType = CmdType::{s};")
            for t, n in params:
                out.append(f"  {t} {n};")
            out.append("};")
            sig = ", ".join(["VkCommandBuffer commandBuffer"] + [f"{t} {n}" for t, n in params])
            out.append(f"VKAPI_ATTR void VKAPI_CALL capture_{s}({sig});")
        out += ["// True for the commands the layer resolves itself and never replays to the driver.",
                "bool is_layer_only_command(CmdType type);", "",
                "// A shallow copy of `cmd` (its pointers still point into the original's arena),",
                "// not linked to any list; nullptr when the arena is out of memory.",
                "CommandHeader* clone_command(CommandArena& a, const CommandHeader& cmd);", "",
                "// sizeof the registry structure with sType `type`, or 0 when it is not known.",
                "size_t structure_size(VkStructureType type);", ""]
        out.append("")
        out.append("// X(Name): every captured command, Name without the vk prefix (CmdDraw).")
        out.append("#define POM_CAPTURED_COMMANDS(X) \\")
        out += [f"  X({cmd_struct_name(c)}) \\" for c in self.captured]
        out.append("")
        out += ["const char* cmd_type_name(CmdType type);", "",
                "// Dispatch to the next layer for every captured command (core or alias name).",
                "struct CommandDispatch {"]
        for c in self.captured:
            out.append(f"  PFN_{c} {cmd_struct_name(c)} = nullptr;")
        out += ["};", "void init_command_dispatch(CommandDispatch& d, PFN_vkGetDeviceProcAddr gdpa, VkDevice device);", "",
                "// The layer's capture entry point for `name`, or nullptr if not captured.",
                "PFN_vkVoidFunction captured_command_entry_point(const char* name);", "",
                "// Device extensions the layer must hide in capture mode: they bring commands",
                "// the generator cannot deep-copy, which would otherwise bypass capture.",
                "extern const char* const kExtensionsWithUncapturedCommands[];",
                "extern const uint32_t kExtensionsWithUncapturedCommandsCount;", "",
                "// Deep copy of a pNext chain into the arena (unknown structures are dropped and logged).",
                "const void* copy_pnext_chain(CommandArena& a, const void* chain);", ""]
        for t in sorted(self.deep_structs):
            out.append(f"void deep_copy(CommandArena& a, {t}& s);")
        out += ["", "class ReplayContext;",
                "// Re-issues one captured command to `ctx`'s command buffer.",
                "void replay_command(const CommandHeader& cmd, ReplayContext& ctx);", ""]
        for c in sorted(CUSTOM_REPLAY & set(self.captured)):
            out.append(f"void replay_{cmd_struct_name(c)}(const {cmd_struct_name(c)}& cmd, ReplayContext& ctx);")
        out += ["", "}  // namespace pom", ""]
        return "\n".join(out)

    def copy_item(self, dst, src, d, len_expr, indent):
        """Lines copying `src` (already shallow-copied into dst) deeply."""
        ind = " " * indent
        tname = self.reg.resolve_type(d.type)
        deep = self.an.needs_deep.get(tname)
        lines = []
        if d.pointers:
            if tname == "void":
                lines.append(f"{ind}{dst} = a.copy_bytes({src}, {len_expr});")
            elif d.len == "null-terminated":
                lines.append(f"{ind}{dst} = a.copy_string({src});")
            elif d.stride:
                lines.append(f"{ind}{dst} = a.copy_strided({src}, {len_expr}, {d.stride});")
            else:
                count = len_expr if d.len or len_expr != "1" else f"({src} ? 1u : 0u)"
                lines.append(f"{ind}{dst} = a.copy_array({src}, {count});")
            if deep:
                lines.append(f"{ind}if ({dst}) for (size_t i = 0; i < size_t({len_expr}); ++i) "
                             f"deep_copy(a, const_cast<{tname}&>({dst}[i]));")
        elif d.array:
            if deep:
                lines.append(f"{ind}for (auto& e : {dst}) deep_copy(a, e);")
        elif deep:
            lines.append(f"{ind}deep_copy(a, {dst});")
        return lines

    def source(self):
        out = ["// Generated by layer/codegen/gen_commands.py from vk.xml. Do not edit.",
               "#include \"commands.gen.h\"", "", "#include <cstring>", "#include <string>", "",
               '#include "capture/command_recorder.h"', '#include "capture/replay.h"',
               '#include "capture/special_commands.h"', '#include "common/log.h"', "",
               "namespace pom {", ""]
        out.append("const char* cmd_type_name(CmdType type) {\n  switch (type) {")
        for c in self.captured + list(LAYER_ONLY_COMMANDS):
            out.append(f"    case CmdType::{cmd_struct_name(c)}: return \"{c}\";")
        out.append("  }\n  return \"unknown\";\n}\n")
        out.append("bool is_layer_only_command(CmdType type) {\n  switch (type) {")
        for c in LAYER_ONLY_COMMANDS:
            out.append(f"    case CmdType::{cmd_struct_name(c)}:")
        out.append("      return true;\n    default:\n      return false;\n  }\n}\n")
        out.append("CommandHeader* clone_command(CommandArena& a, const CommandHeader& cmd) {")
        out.append("  CommandHeader* copy = nullptr;")
        out.append("  switch (cmd.type) {")
        for c in self.captured + list(LAYER_ONLY_COMMANDS):
            s = cmd_struct_name(c)
            out.append(f"    case CmdType::{s}: copy = a.copy_array(static_cast<const {s}*>(&cmd), 1); break;")
        out.append("  }")
        out.append("  if (copy) copy->next = nullptr;")
        out.append("  return copy;")
        out.append("}\n")
        out.append("size_t structure_size(VkStructureType type) {\n  switch (type) {")
        seen_stypes = set()
        for t in sorted(self.reg.types):
            if t not in self.reg.enabled_types or self.reg.category(t) != "struct":
                continue
            st = self.stype_of(t)
            if not st or st in seen_stypes or "," in st:
                continue
            seen_stypes.add(st)
            out.append(f"    case {st}: return sizeof({t});")
        out.append("    default: return 0;\n  }\n}\n")
        # Struct deep copies.
        for t in self.deep_structs:
            if t in CUSTOM_STRUCT_COPY:
                continue
            out.append(f"void deep_copy(CommandArena& a, {t}& s) {{")
            out.append("  (void)a;")
            for m in self.reg.members(t):
                if m.bitfield:
                    continue
                if m.name == "pNext":
                    cast = "" if m.is_const else "const_cast<void*>"
                    out.append(f"  s.pNext = {cast}(copy_pnext_chain(a, s.pNext));")
                    continue
                len_expr = self.an.member_len_expr(t, m) if m.pointers else None
                cast_dst = f"s.{m.name}"
                out += self.copy_item(cast_dst, f"s.{m.name}", m, len_expr, 2)
            out.append("}\n")
        # pNext chain copy.
        out.append("const void* copy_pnext_chain(CommandArena& a, const void* chain) {")
        out.append("  if (!chain) return nullptr;")
        out.append("  const auto* base = static_cast<const VkBaseInStructure*>(chain);")
        out.append("  switch (base->sType) {")
        emitted = set()
        for t in self.chain_structs:
            st = self.stype_of(t)
            if not st or st in emitted:
                continue
            emitted.add(st)
            out.append(f"    case {st}: {{")
            out.append(f"      auto* copy = a.copy_array(static_cast<const {t}*>(chain), 1);")
            if self.an.needs_deep.get(t):
                out.append(f"      if (copy) deep_copy(a, *copy);")
            out.append("      return copy;")
            out.append("    }")
        out.append("    default:")
        out.append("      log_once(LogLevel::warn, \"pnext:\" + std::to_string(base->sType),")
        out.append("               \"structure type %d in a pNext chain of a recorded command is not known to the \"")
        out.append("               \"layer; it is dropped from the replay\", static_cast<int>(base->sType));")
        out.append("      return copy_pnext_chain(a, base->pNext);")
        out.append("  }")
        out.append("}\n")
        # Capture entry points.
        for c in self.captured:
            s = cmd_struct_name(c)
            params = self.reg.commands[c]
            if c in CUSTOM_CAPTURE:
                continue
            sig = ", ".join(p.c_param() for p in params)
            out.append(f"static VKAPI_ATTR void VKAPI_CALL capture_{s}({sig}) {{")
            out.append(f"  CommandRecorder* rec = recorder_for({params[0].name}, \"{c}\");")
            out.append("  if (!rec) return;")
            out.append(f"  {s}* c = rec->allocate<{s}>();")
            out.append("  if (!c) return;")
            out.append("  CommandArena& a = rec->arena();")
            out.append("  (void)a;")
            for p in params[1:]:
                if p.array and not p.pointers:
                    out.append(f"  std::memcpy(c->{p.name}, {p.name}, sizeof(c->{p.name}));")
                    continue
                if p.pointers:
                    len_expr = self.param_len_expr(c, p, params) if p.len else "1"
                    out += self.copy_item(f"c->{p.name}", p.name, p, len_expr, 2)
                    continue
                out.append(f"  c->{p.name} = {p.name};")
                if self.an.needs_deep.get(self.reg.resolve_type(p.type)):
                    out.append(f"  deep_copy(a, c->{p.name});")
            for p in params[1:]:
                if p.stride:  # the copy is packed
                    out.append(f"  c->{p.stride} = sizeof(*c->{p.name});")
            out.append("  rec->commit(c);")
            out.append("}\n")
        for c, params in LAYER_ONLY_COMMANDS.items():
            s = cmd_struct_name(c)
            sig = ", ".join(["VkCommandBuffer commandBuffer"] + [f"{t} {n}" for t, n in params])
            out.append(f"VKAPI_ATTR void VKAPI_CALL capture_{s}({sig}) {{")
            out.append(f"  CommandRecorder* rec = recorder_for(commandBuffer, \"{c}\");")
            out.append("  if (!rec) return;")
            out.append(f"  {s}* c = rec->allocate<{s}>();")
            out.append("  if (!c) return;")
            for _, n in params:
                out.append(f"  c->{n} = {n};")
            out.append("  rec->commit(c);")
            out.append("}\n")
        # Replay.
        out.append("void replay_command(const CommandHeader& cmd, ReplayContext& ctx) {")
        out.append("  switch (cmd.type) {")
        for c in self.captured:
            s = cmd_struct_name(c)
            out.append(f"    case CmdType::{s}: {{")
            out.append(f"      [[maybe_unused]] const auto& c = static_cast<const {s}&>(cmd);")
            if c in CUSTOM_REPLAY:
                out.append(f"      replay_{s}(c, ctx);")
            else:
                args = ", ".join(["ctx.target()"] + [f"c.{p.name}" for p in self.reg.commands[c][1:]])
                out.append(f"      ctx.dispatch().{s}({args});")
            out.append("      break;")
            out.append("    }")
        for c in LAYER_ONLY_COMMANDS:
            out.append(f"    case CmdType::{cmd_struct_name(c)}:")
        out.append("      break;  // resolved by the layer at submit; the driver does not know it")
        out.append("  }")
        out.append("}\n")
        # Dispatch init and entry point table.
        out.append("void init_command_dispatch(CommandDispatch& d, PFN_vkGetDeviceProcAddr gdpa, VkDevice device) {")
        for c in self.captured:
            s = cmd_struct_name(c)
            out.append(f"  d.{s} = reinterpret_cast<PFN_{c}>(gdpa(device, \"{c}\"));")
            for al in self.aliases.get(c, []):
                out.append(f"  if (!d.{s}) d.{s} = reinterpret_cast<PFN_{c}>(gdpa(device, \"{al}\"));")
        out.append("}\n")
        out.append("namespace {\nstruct EntryPoint {\n  const char* name;\n  PFN_vkVoidFunction function;\n};\n"
                   "const EntryPoint kEntryPoints[] = {")
        for c in self.captured:
            s = cmd_struct_name(c)
            fn = f"capture_{s}"
            for n in [c] + self.aliases.get(c, []):
                out.append(f"    {{\"{n}\", reinterpret_cast<PFN_vkVoidFunction>(&{fn})}},")
        out.append("};\n}  // namespace\n")
        out.append("PFN_vkVoidFunction captured_command_entry_point(const char* name) {")
        out.append("  for (const EntryPoint& e : kEntryPoints)")
        out.append("    if (std::strcmp(e.name, name) == 0) return e.function;")
        out.append("  return nullptr;")
        out.append("}\n")
        hidden = sorted({self.reg.enabled_commands[c] for c in self.uncaptured if self.reg.enabled_commands.get(c)}
                        | {ext for c in self.uncaptured for ext, cmds in self.reg.extension_commands.items()
                           if c in cmds or any(self.reg.resolve_command(x) == c for x in cmds)})
        out.append("const char* const kExtensionsWithUncapturedCommands[] = {")
        out += [f"    \"{e}\"," for e in hidden] or ["    nullptr,"]
        out.append("};")
        out.append(f"const uint32_t kExtensionsWithUncapturedCommandsCount = {len(hidden)};\n")
        out.append("}  // namespace pom\n")
        self.hidden = hidden
        return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--registry", required=True)
    ap.add_argument("--header", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--report", help="write what is and is not captured to this file")
    args = ap.parse_args()
    gen = Generator(Registry(args.registry))
    gen.analyse()
    header, source = gen.header(), gen.source()
    for path, text in ((args.header, header), (args.source, source)):
        try:
            with open(path) as f:
                if f.read() == text:
                    continue
        except OSError:
            pass
        with open(path, "w") as f:
            f.write(text)
    if args.report:
        with open(args.report, "w") as f:
            f.write(f"captured commands: {len(gen.captured)}\n")
            for c, r in sorted(gen.uncaptured.items()):
                f.write(f"not captured: {c}: {r}\n")
            for e in gen.hidden:
                f.write(f"hidden extension: {e}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
