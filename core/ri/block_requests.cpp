// The nesting requests: FrameBegin/End, WorldBegin/End, AttributeBegin/End,
// TransformBegin/End, and what they save and restore. WorldEnd hands the
// frame's Scene to the frame handler.
#include "core/ri/context.h"
#include "core/ri/context_state.h"
#include "core/ri/request_args.h"

namespace reyes {

const char* RiContext::beginRequestName(BlockKind kind) {
  switch (kind) {
    case BlockKind::Frame: return "FrameBegin";
    case BlockKind::World: return "WorldBegin";
    case BlockKind::Attribute: return "AttributeBegin";
    case BlockKind::Transform: return "TransformBegin";
    case BlockKind::Solid: return "SolidBegin";
  }
  return "?";
}

void RiContext::pushBlock(BlockKind kind, const FileLoc& loc) {
  Block b;
  b.kind = kind;
  b.loc = loc;
  b.attributes = attributes_;
  b.ctm = ctm_;
  b.ctmMotion = ctmMotion_;
  if (kind == BlockKind::Frame || kind == BlockKind::World) {
    b.scoped = std::make_unique<Block::Scoped>();
    Block::Scoped& s = *b.scoped;
    if (kind == BlockKind::Frame) s.options = options_;
    s.frameNumber = frameNumber_;
    s.cameraFromWorld = cameraFromWorld_;
    s.cameraFromWorldMotion = cameraFromWorldMotion_;
    s.lights = lights_;
    s.lightHandles = lightHandles_;
    s.objects = objects_;
  }
  blocks_.push_back(std::move(b));
}

void RiContext::popBlock() {
  Block& b = blocks_.back();
  ctm_ = b.ctm;
  ctmMotion_ = std::move(b.ctmMotion);
  if (b.kind != BlockKind::Transform) attributes_ = std::move(b.attributes);
  if (b.scoped) {
    Block::Scoped& s = *b.scoped;
    if (b.kind == BlockKind::Frame) options_ = std::move(s.options);
    frameNumber_ = s.frameNumber;
    cameraFromWorld_ = s.cameraFromWorld;
    cameraFromWorldMotion_ = std::move(s.cameraFromWorldMotion);
    lights_ = std::move(s.lights);
    lightHandles_ = std::move(s.lightHandles);
    objects_ = std::move(s.objects);
  }
  if (b.kind == BlockKind::World) {
    inWorld_ = false;
    surfaces_.clear();
  }
  const bool solid = b.kind == BlockKind::Solid;
  blocks_.pop_back();
  if (solid && !innermostSolid()) solidTree_.reset();  // the outermost solid is complete
}

// Closes the blocks opened after blocks_[depth - 1], innermost first, each
// with a diagnostic at its begin request.
void RiContext::closeBlocksAbove(size_t depth, const std::string& request, bool asErrors) {
  while (blocks_.size() > depth) {
    const Block& b = blocks_.back();
    std::string message = std::string(beginRequestName(b.kind)) + " is not closed " +
                          (request.empty() ? std::string("at the end of the input") : "before " + request);
    if (b.kind == BlockKind::World) message += "; the world is not rendered";
    Diagnostic d{asErrors ? Severity::Error : Severity::Warning, b.loc, beginRequestName(b.kind), message};
    sink_.report(std::move(d));
    popBlock();
  }
}

namespace {
// Index + 1 of the innermost open block of `kind`, or 0.
template <class Blocks, class Kind>
size_t innermost(const Blocks& blocks, Kind kind) {
  for (size_t i = blocks.size(); i > 0; --i)
    if (blocks[i - 1].kind == kind) return i;
  return 0;
}
}  // namespace

// version 3.03
void RiContext::version(RequestArgs& args) {
  args.number();
  args.expectEnd();
}

// FrameBegin [frame]
void RiContext::frameBegin(RequestArgs& args) {
  int frame = args.atEnd() ? 0 : args.integer("a frame number");
  args.expectEnd();
  if (inWorld_) args.fail("FrameBegin inside WorldBegin/WorldEnd; ignored");
  if (size_t open = innermost(blocks_, BlockKind::Frame))
    args.fail("FrameBegin inside the frame begun at " + blocks_[open - 1].loc.toString() + "; ignored");
  pushBlock(BlockKind::Frame, args.loc());
  frameNumber_ = frame;
}

// FrameEnd
void RiContext::frameEnd(RequestArgs& args) { endBlock(args, BlockKind::Frame); }

// WorldBegin: the current transformation becomes the world-to-camera transform.
void RiContext::worldBegin(RequestArgs& args) {
  args.expectEnd();
  if (inWorld_) {
    size_t open = innermost(blocks_, BlockKind::World);
    args.fail("WorldBegin inside the world begun at " + blocks_[open - 1].loc.toString() + "; ignored");
  }
  pushBlock(BlockKind::World, args.loc());
  cameraFromWorld_ = ctm_;
  cameraFromWorldMotion_ = ctmMotion_;  // a motion block before WorldBegin moves the camera
  options_.cameraFromWorld = cameraFromWorld_;
  // The world's textures: a new cache, so a map made since the last frame is read anew.
  textures_ = makeTextureContext(args.loc());
  repellerGrounds_.clear();
  shadersFound_.clear();  // a shader compiled since the last frame is read anew
  inWorld_ = true;
  surfaces_.clear();
  instancedRequests_ = 0;
  instancingStopped_ = false;
}

// WorldEnd: the frame is complete.
void RiContext::worldEnd(RequestArgs& args) { endBlock(args, BlockKind::World); }

// AttributeBegin: saves the attributes and the transformation.
void RiContext::attributeBegin(RequestArgs& args) {
  args.expectEnd();
  pushBlock(BlockKind::Attribute, args.loc());
}

// AttributeEnd
void RiContext::attributeEnd(RequestArgs& args) { endBlock(args, BlockKind::Attribute); }

// TransformBegin: saves the transformation only.
void RiContext::transformBegin(RequestArgs& args) {
  args.expectEnd();
  pushBlock(BlockKind::Transform, args.loc());
}

// TransformEnd
void RiContext::transformEnd(RequestArgs& args) { endBlock(args, BlockKind::Transform); }

void RiContext::endBlock(RequestArgs& args, BlockKind kind) {
  args.expectEnd();
  size_t open = innermost(blocks_, kind);
  bool outerBlock = kind == BlockKind::Frame || kind == BlockKind::World;
  if (open == 0 || (!outerBlock && open != blocks_.size())) {
    std::string message = std::string("no matching ") + beginRequestName(kind);
    if (!blocks_.empty())
      message += " (the innermost open block is " + std::string(beginRequestName(blocks_.back().kind)) + " at " +
                 blocks_.back().loc.toString() + ")";
    args.fail(message + "; ignored");
  }
  // Frame and world ends close what was left open inside them.
  closeBlocksAbove(open, args.name(), true);
  if (kind == BlockKind::World)
    finishWorld(args.loc());
  else
    popBlock();
}

void RiContext::finishWorld(const FileLoc& loc) {
  shadersFound_.clear();  // those of the world, not of the next frame's options
  Scene scene;
  scene.options = options_;
  scene.frameNumber = frameNumber_;
  scene.cameraFromWorld = cameraFromWorld_;
  scene.surfaces = std::move(surfaces_);
  for (const auto& s : scene.surfaces)
    if (s->motion()) scene.options.motionBlocks = true;
  scene.lights = lights_;
  scene.worldEndLoc = loc;
  scene.textures = textures_;
  popBlock();
  ++framesRendered_;
  if (onWorldEnd_) onWorldEnd_(scene);
}

// Open blocks are reported at their begin requests, more useful than the end.
void RiContext::endOfInput(const FileLoc&) {
  if (motion_) {
    sink_.warning(motion_->loc, "MotionBegin", "MotionBegin is not closed at the end of the input");
    motion_.reset();
  }
  if (recording_) {
    sink_.warning(recording_->loc, "ObjectBegin",
                  "ObjectBegin is not closed at the end of the input; the object is discarded");
    recording_.reset();
  }
  closeBlocksAbove(0, "", false);
}

}  // namespace reyes
