"""Small RGB-D segmentation nets: strided conv encoder, FPN-style or U-Net decoder.

`SegNet` (arch `fpn`): four encoder stages (strides 2, 4, 8, 16) and a decoder that
upsamples, adds the lateral 1x1 projection of each skip and refines with one 3x3 conv, ending
at stride 2; logits are bilinearly upsampled to the input size. `width` scales every stage
(width 16: ~0.2 M params).

`UNet` (arch `unet`): the same encoder, a dilated context conv at stride 16, and a decoder
that concatenates each skip (the last one: the input RGB-D itself) and refines it with a 3x3
conv down to stride 1, so thin parts (chair legs and backs, 1-2 pixels wide at 160 x 120)
keep their own logits instead of being blurred over from stride 2.

Plain convs, batch norm and ReLU only, so the ONNX export runs anywhere.
"""

from __future__ import annotations

import torch
from torch import nn
from torch.nn import functional as F

IN_CHANNELS = 4  # RGB + depth


def conv_bn(cin: int, cout: int, stride: int = 1, k: int = 3, dilation: int = 1) -> nn.Sequential:
    """Conv (no bias) + batch norm + ReLU."""
    return nn.Sequential(
        nn.Conv2d(
            cin, cout, k, stride=stride, padding=dilation * (k // 2), dilation=dilation, bias=False
        ),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


class SegNet(nn.Module):
    """(N, 4, H, W) normalised RGB-D -> (N, num_classes, H, W) logits."""

    def __init__(self, num_classes: int, width: int = 16) -> None:
        super().__init__()
        c1, c2, c3, c4 = width, 2 * width, 4 * width, 6 * width
        self.enc1 = conv_bn(IN_CHANNELS, c1, stride=2)
        self.enc2 = nn.Sequential(conv_bn(c1, c2, stride=2), conv_bn(c2, c2))
        self.enc3 = nn.Sequential(conv_bn(c2, c3, stride=2), conv_bn(c3, c3))
        self.enc4 = nn.Sequential(conv_bn(c3, c4, stride=2), conv_bn(c4, c4))
        self.lat3 = nn.Conv2d(c4, c3, 1)
        self.dec3 = conv_bn(c3, c3)
        self.lat2 = nn.Conv2d(c3, c2, 1)
        self.dec2 = conv_bn(c2, c2)
        self.lat1 = nn.Conv2d(c2, c1, 1)
        self.dec1 = conv_bn(c1, c1)
        self.head = nn.Conv2d(c1, num_classes, 1)

    @staticmethod
    def _up(x: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
        return F.interpolate(x, size=like.shape[-2:], mode="bilinear", align_corners=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Logits at the input resolution."""
        e1 = self.enc1(x)
        e2 = self.enc2(e1)
        e3 = self.enc3(e2)
        e4 = self.enc4(e3)
        d3 = self.dec3(e3 + self._up(self.lat3(e4), e3))
        d2 = self.dec2(e2 + self._up(self.lat2(d3), e2))
        d1 = self.dec1(e1 + self._up(self.lat1(d2), e1))
        return self._up(self.head(d1), x)


class UNet(nn.Module):
    """(N, 4, H, W) normalised RGB-D -> (N, num_classes, H, W) logits, decoded to stride 1.

    The encoder (`enc1`-`enc4`) has SegNet's layers and shapes, so a trained SegNet can warm
    start it; `ctx` adds a dilated conv at stride 16 for context (armchair or sofa?), and the
    last decoder stage sees the raw RGB-D at full resolution.
    """

    def __init__(self, num_classes: int, width: int = 16) -> None:
        super().__init__()
        c1, c2, c3, c4 = width, 2 * width, 4 * width, 6 * width
        c0 = max(width // 2, 8)
        self.enc1 = conv_bn(IN_CHANNELS, c1, stride=2)
        self.enc2 = nn.Sequential(conv_bn(c1, c2, stride=2), conv_bn(c2, c2))
        self.enc3 = nn.Sequential(conv_bn(c2, c3, stride=2), conv_bn(c3, c3))
        self.enc4 = nn.Sequential(conv_bn(c3, c4, stride=2), conv_bn(c4, c4))
        self.ctx = conv_bn(c4, c4, dilation=2)
        self.dec3 = conv_bn(c4 + c3, c3)
        self.dec2 = conv_bn(c3 + c2, c2)
        self.dec1 = conv_bn(c2 + c1, c1)
        self.dec0 = conv_bn(c1 + IN_CHANNELS, c0)
        self.head = nn.Conv2d(c0, num_classes, 1)

    @staticmethod
    def _up_cat(x: torch.Tensor, skip: torch.Tensor) -> torch.Tensor:
        up = F.interpolate(x, size=skip.shape[-2:], mode="bilinear", align_corners=False)
        return torch.cat([up, skip], dim=1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Logits at the input resolution."""
        e1 = self.enc1(x)
        e2 = self.enc2(e1)
        e3 = self.enc3(e2)
        e4 = self.ctx(self.enc4(e3))
        d3 = self.dec3(self._up_cat(e4, e3))
        d2 = self.dec2(self._up_cat(d3, e2))
        d1 = self.dec1(self._up_cat(d2, e1))
        return self.head(self.dec0(self._up_cat(d1, x)))


ARCHS = {"fpn": SegNet, "unet": UNet}


def make_model(arch: str, num_classes: int, width: int) -> nn.Module:
    """The network of an architecture name (`fpn` is the original SegNet)."""
    try:
        return ARCHS[arch](num_classes, width)
    except KeyError:
        raise ValueError(f"unknown arch {arch!r}; one of {sorted(ARCHS)}") from None


def num_params(model: nn.Module) -> int:
    """Trainable parameter count."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
