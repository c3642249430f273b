"""The procedural-sentence classifier: all-MiniLM-L6-v2 with LoRA adapters, trained on SPKS.

``TransformerScorer`` implements the pipeline's ``ProceduralScorer`` protocol (``core.kinds``).
torch and transformers are imported only when a model is loaded or trained.
"""

from core.classifier.model import TRAIN_COMMAND, WEIGHTS_DIR, WeightsError
from core.classifier.scorer import TransformerScorer

__all__ = ["TRAIN_COMMAND", "WEIGHTS_DIR", "TransformerScorer", "WeightsError"]
